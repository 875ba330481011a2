// The stage slots of the render thread: each stage of the pipeline runs either its
// reference (C++, or for raster the Canvas 2D variant) or a student's function. A
// student stage is one call on the whole frame (house rule 3) with the one
// StageFrame this module instance keeps, refreshed just before; then the contract
// check (house rule 4: checked once, at the boundary) unless it was switched off.
//
// A stage that throws, or leaves the frame broken, goes back to the reference at
// once: the caller abandons that frame and renders the next one without it. So
// does a stage that returns a Promise: its work would land after its frame. What a
// stage wrote into the triangle list (read only) is undone when the check runs,
// which it fails, and when the stage fails.
import { STAGES, type EaselCore, type StageName } from '../core';
import { StageFrame } from './stage-frame';
import type { StudentCallReply } from '../protocol';
import { StageWatch } from '../stage-watch';
import {
  loadStage,
  locateError,
  type GivenModules,
  type LocatedError,
  type ModuleLoader,
  type StageModules,
  type StudentStage,
} from '../student-code';

export interface StageFailure {
  stage: StageName;
  kind: 'runtime' | 'contract';
  error: LocatedError;
}

/** The options a stage sees on its frame. */
export interface FrameLook {
  shading: string;
  zbuffer: boolean;
  cull: boolean;
}

export type SetCodeResult = { ok: true } | { ok: false; error: LocatedError };

export class StageSlots {
  /** The contract check after each student stage (on by default; off for speed runs). */
  contract = true;
  /** Bit i set: stage i runs student code. */
  mask = 0;

  private readonly functions: Array<StudentStage | null> = STAGES.map(() => null);
  private readonly modules: Array<StageModules | null> = STAGES.map(() => null);
  private readonly exported: Array<Record<string, unknown> | null> = STAGES.map(() => null);
  private readonly latest = STAGES.map(() => 0); // the newest load asked for, per stage
  private frame: StageFrame | null = null; // one per module instance
  private frameCore: EaselCore | null = null;
  private list = new KeptList(); // of the frame's core
  /** Where the main thread can see which stage runs student code (stage-watch.ts). */
  watch = new StageWatch(null);

  has(stage: number): boolean {
    return (this.mask & (1 << stage)) !== 0;
  }

  /** Compiles a stage's source (with its helpers and the page's given modules) and
   * puts it in the slot from the next frame on, unless the slot was given something
   * else meanwhile. */
  async load(
    stage: number,
    source: string,
    helpers: string,
    given: GivenModules,
    loader?: ModuleLoader,
  ): Promise<SetCodeResult> {
    const ticket = ++this.latest[stage];
    const loaded = await loadStage(source, helpers, given, loader);
    if (!loaded.ok) return loaded;
    if (ticket === this.latest[stage]) this.set(stage, loaded.value, loaded.modules, loaded.exports);
    return { ok: true };
  }

  set(stage: number, fn: StudentStage, modules: StageModules, exports: Record<string, unknown> = {}): void {
    this.functions[stage] = fn;
    this.modules[stage] = modules;
    this.exported[stage] = exports;
    this.mask |= 1 << stage;
  }

  /** Calls a function the student's module for `stage` exports, watched like a stage
   * (a call that never returns gets the render thread restarted). */
  call(stage: number, name: string, input: unknown[]): StudentCallReply {
    const fn = this.exported[stage]?.[name];
    if (!this.has(stage) || typeof fn !== 'function') return null;
    this.watch.enter(stage);
    try {
      return { ok: true, value: fn(...input) };
    } catch (error) {
      return { ok: false, error: locateError(error, this.modules[stage]!) };
    } finally {
      this.watch.leave();
    }
  }

  /** Back to the reference (a load still on its way is dropped). */
  clear(stage: number): void {
    this.latest[stage]++;
    this.functions[stage] = null;
    this.modules[stage] = null;
    this.exported[stage] = null;
    this.mask &= ~(1 << stage);
  }

  /**
   * Runs stage `stage`'s student function on the frame in progress, then the
   * contract check. Null when both pass; otherwise what went wrong, and the stage
   * is on the reference again. Allocates nothing when all goes well.
   */
  run(core: EaselCore, stage: number, look: FrameLook): StageFailure | null {
    const fn = this.functions[stage]!;
    let frame = this.frame;
    if (!frame || this.frameCore !== core) {
      frame = this.frame = new StageFrame(core);
      this.frameCore = core;
      this.list = new KeptList();
    }
    frame.refresh(look);
    this.list.keep(core, frame);
    this.watch.enter(stage);
    let result: unknown;
    try {
      result = fn(frame);
    } catch (error) {
      this.watch.leave();
      return this.fail(frame, stage, 'runtime', locateError(error, this.modules[stage]!));
    }
    this.watch.leave();
    if (result instanceof Promise) {
      ignoreRejection(result);
      return this.fail(frame, stage, 'runtime', {
        message: `the ${STAGES[stage]} stage returned a Promise: a stage must do all its work before it returns, so it cannot be async or await anything`,
      });
    }
    if (!this.contract) return null;
    const changed = this.list.restore(frame);
    if (changed)
      return this.fail(frame, stage, 'contract', { message: `after the ${STAGES[stage]} stage: ${changed}` });
    const fault = frame.pixelFault;
    if (fault) {
      const { width: w, height: h } = frame;
      return this.fail(frame, stage, 'contract', {
        message: `after the ${STAGES[stage]} stage: setPixel(${fault.x}, ${fault.y}) is outside the ${w}x${h} framebuffer; x must be a whole number from 0 to ${w - 1} and y from 0 to ${h - 1}`,
      });
    }
    const broken = core.checkStage(STAGES[stage]);
    return broken === null ? null : this.fail(frame, stage, 'contract', { message: broken });
  }

  /** The frame is given up: the triangle list as the scene made it, the depth buffer
   * as the frame began (cleared to the far plane), and the stage on the reference. */
  private fail(frame: StageFrame, stage: number, kind: StageFailure['kind'], error: LocatedError): StageFailure {
    this.list.restore(frame);
    frame.depth?.fill(1);
    this.clear(stage);
    return { stage: STAGES[stage], kind, error };
  }
}

/** A promise a stage returned settles after its frame: a rejection then is no one's to hear. */
function ignoreRejection(promise: Promise<unknown>): void {
  try {
    Promise.prototype.then.call(promise, undefined, () => {});
  } catch {
    // a Promise subclass of the student's that refuses even that: nothing to undo
  }
}

// The list fields of the frame, by the names of their streams.
const LIST_FIELDS = [
  ['listPosition', 'listPositions'],
  ['listNormal', 'listNormals'],
  ['listIndex', 'indices'],
  ['listColor', 'listColors'],
  ['listUV', 'listUVs'],
] as const;
type ListView = StageFrame[(typeof LIST_FIELDS)[number][1]];

/**
 * The triangle list as the scene made it. The frame's list fields view the scene's
 * own list, which every later frame starts from, on the reference too; a typed
 * array cannot be made read only, so a copy is kept to find a stage's writes into
 * it and undo them. Both are compared as 32-bit words, in one loop for every
 * stream (one that reads floats and integers both is slower).
 */
class KeptList {
  private readonly copies: ListView[] = LIST_FIELDS.map(() => new Float32Array(0));
  private readonly copyWords: Uint32Array<ArrayBufferLike>[] = LIST_FIELDS.map(() => new Uint32Array(0));
  private readonly views: ListView[] = LIST_FIELDS.map(() => new Float32Array(0)); // the frame's, as last seen
  private readonly viewWords: Uint32Array<ArrayBufferLike>[] = LIST_FIELDS.map(() => new Uint32Array(0));
  private version = -1;

  /** Copies the list when the scene changed, or when it has a stream it did not
   * have (normals and uvs are made when a stage first needs them). */
  keep(core: EaselCore, frame: StageFrame): void {
    const version = core.sceneVersion('geometry');
    for (let i = 0; i < LIST_FIELDS.length; i++) {
      const view = this.see(frame, i);
      if (version === this.version && view.length === this.copies[i].length) continue;
      this.copies[i] = view.slice();
      this.copyWords[i] = words(this.copies[i]);
    }
    this.version = version;
  }

  /** Puts back what a stage changed in the list; says what its first change was, or null. */
  restore(frame: StageFrame): string | null {
    let first: string | null = null;
    for (let i = 0; i < LIST_FIELDS.length; i++) {
      this.see(frame, i);
      const now = this.viewWords[i];
      const was = this.copyWords[i];
      for (let k = 0; k < now.length; k++) {
        if (now[k] === was[k]) continue;
        first ??= `${LIST_FIELDS[i][0]}[${k}] was changed from ${this.copies[i][k]} to ${this.views[i][k]}; the triangle list is read only (it was put back)`;
        now[k] = was[k];
      }
    }
    return first;
  }

  /** The frame's view of list stream i, with its words viewed again when it moved. */
  private see(frame: StageFrame, i: number): ListView {
    const view = frame[LIST_FIELDS[i][1]];
    if (view !== this.views[i]) {
      this.views[i] = view;
      this.viewWords[i] = words(view);
    }
    return view;
  }
}

function words(view: ListView): Uint32Array<ArrayBufferLike> {
  return new Uint32Array(view.buffer, view.byteOffset, view.length);
}
