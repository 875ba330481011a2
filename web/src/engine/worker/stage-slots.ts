// The stage slots of the render thread: each stage of the pipeline runs either its
// reference (C++, or for raster the Canvas 2D variant) or a student's function. A
// student stage is one call on the whole frame (house rule 3) with the one
// StageFrame this module instance keeps, refreshed just before; then the contract
// check (house rule 4: checked once, at the boundary) unless it was switched off.
//
// A stage that throws, or leaves the frame broken, goes back to the reference at
// once: the caller abandons that frame and renders the next one without it.
import { STAGES, type EaselCore, type StageName } from '../core';
import { StageFrame } from './stage-frame';
import type { StudentCallReply } from '../protocol';
import { StageWatch } from '../stage-watch';
import {
  loadStage,
  locateError,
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
  /** Where the main thread can see which stage runs student code (stage-watch.ts). */
  watch = new StageWatch(null);

  has(stage: number): boolean {
    return (this.mask & (1 << stage)) !== 0;
  }

  /** Compiles a stage's source (and its helpers) and puts it in the slot from the
   * next frame on, unless the slot was given something else meanwhile. */
  async load(stage: number, source: string, helpers: string, loader?: ModuleLoader): Promise<SetCodeResult> {
    const ticket = ++this.latest[stage];
    const loaded = await loadStage(source, helpers, loader);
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
    }
    frame.refresh(look);
    this.watch.enter(stage);
    try {
      fn(frame);
    } catch (error) {
      this.watch.leave();
      return this.fail(stage, 'runtime', locateError(error, this.modules[stage]!));
    }
    this.watch.leave();
    if (!this.contract) return null;
    const fault = frame.pixelFault;
    if (fault) {
      const { width: w, height: h } = frame;
      return this.fail(stage, 'contract', {
        message: `after the ${STAGES[stage]} stage: setPixel(${fault.x}, ${fault.y}) is outside the ${w}x${h} framebuffer; x must be a whole number from 0 to ${w - 1} and y from 0 to ${h - 1}`,
      });
    }
    const broken = core.checkStage(STAGES[stage]);
    return broken === null ? null : this.fail(stage, 'contract', { message: broken });
  }

  private fail(stage: number, kind: StageFailure['kind'], error: LocatedError): StageFailure {
    this.clear(stage);
    return { stage: STAGES[stage], kind, error };
  }
}
