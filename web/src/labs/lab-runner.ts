// Frames for the lab checks: a frame runs the stages in order up to the one a check
// looks at, each on the reference or (for the stages the lab asks for) the
// student's function, and a copy of what the frame holds after that stage comes
// back. Run once with the student's stages and once all on the reference, the two
// copies differ only by what the student's stage did: the stages before it ran the
// reference both times, on the same input.
//
// The student's functions are kept here and put in their slots again before every
// frame, so a stage that threw in one check (and went back to the reference, as a
// failing stage does) is the student's again in the next.
import { STAGES, type EaselCore, type StageName } from '../engine/core';
import { StageFrame } from '../engine/worker/stage-frame';
import { StageSlots, type FrameLook } from '../engine/worker/stage-slots';
import {
  NO_GIVEN,
  loadStage,
  type LocatedError,
  type ModuleLoader,
  type StageModules,
  type StudentStage,
} from '../engine/student-code';
import type { LabCode } from './check-protocol';
import type { LabChecks } from './lab-check';

/** What a frame holds after the stage a check looks at: copies, the check's to keep. */
export interface Snapshot {
  positions: Float32Array;
  normals: Float32Array;
  colors: Float32Array;
  uvs: Float32Array;
  tangents: Float32Array;
  faceColors: Float32Array;
  visible: Uint32Array;
  indices: Uint32Array;
  /** The colour buffer, RGBA8 (after the raster stage). */
  pixels: Uint8ClampedArray;
  depth: Float32Array | null;
  width: number;
  height: number;
}

/** The student's stage failed in a check's frame: it threw, or broke the frame. */
export class StageFailed extends Error {
  constructor(
    readonly stage: StageName,
    readonly kind: 'runtime' | 'contract',
    readonly error: LocatedError,
  ) {
    const where =
      error.line !== undefined
        ? ` (line ${error.line}${error.column !== undefined ? `, column ${error.column}` : ''})`
        : '';
    super(`your ${stage} stage ${kind === 'runtime' ? 'threw' : 'broke the frame'}${where}: ${error.message}`);
  }
}

/** Hides from the student's stage what the reference worked out for it (the matrices a lab asks to build). */
export type Hide = (frame: StageFrame) => void;

/** Changes the frame after a stage, before the next: a check that draws one triangle at a time keeps only that one. */
export interface Edit {
  after: StageName;
  edit: (frame: StageFrame) => void;
}

export class LabRunner {
  readonly core: EaselCore;
  /** The options a stage sees on its frame: set by the check with the core's. */
  readonly look: FrameLook = { shading: 'wireframe', zbuffer: false, cull: true };
  private readonly slots = new StageSlots();
  private readonly frame: StageFrame;
  private readonly own = new Map<
    number,
    { fn: StudentStage; modules: StageModules; exports: Record<string, unknown> }
  >();
  private hide: Hide | null = null;
  /** The bytes of the model files the lab's checks load, by name (LabChecks.models). */
  readonly models = new Map<string, Uint8Array>();

  /** `beat` hears the end of every frame: the watchdog's sign of life. */
  constructor(
    core: EaselCore,
    private readonly beat: () => void = () => {},
  ) {
    this.core = core;
    this.frame = new StageFrame(core);
  }

  /**
   * Compiles the student's code for each stage the lab checks, in order, with the
   * lab's own given modules: whatever else `code` holds, a stage imports the lab's
   * text. `loading` hears each stage as its top level is about to run. The first
   * stage that does not load, and its error, located; null when all load.
   */
  async loadLab(
    lab: Pick<LabChecks, 'stages' | 'given'>,
    code: LabCode,
    loading: (stage: StageName) => void = () => {},
    loader?: ModuleLoader,
  ): Promise<{ stage: StageName; error: LocatedError } | null> {
    for (const stage of lab.stages) {
      loading(stage);
      const loaded = await loadStage(code.stages[stage] ?? '', code.helpers, lab.given ?? NO_GIVEN, loader);
      if (!loaded.ok) return { stage, error: loaded.error };
      this.own.set(STAGES.indexOf(stage), { fn: loaded.value, modules: loaded.modules, exports: loaded.exports });
    }
    return null;
  }

  /** What the student's module for `stage` exports (a lab may ask for functions beside the stage); empty when none is loaded. */
  exports(stage: StageName): Record<string, unknown> {
    return this.own.get(STAGES.indexOf(stage))?.exports ?? {};
  }

  /** Loads a model file the runner was handed, centred as the page loads it. */
  loadModel(name: string): void {
    const bytes = this.models.get(name);
    if (!bytes) throw new Error(`the model '${name}' is not in this deployment (npm run models brings it in)`);
    this.core.loadModel(bytes);
  }

  /** No student stages: every stage on the reference until the next load. */
  forget(): void {
    this.own.clear();
  }

  /** The lab's hiding, applied before each student stage. */
  setHide(hide: Hide | null): void {
    this.hide = hide;
  }

  /** Sets options on the core and on what the student's frame says of them. */
  set(options: Parameters<EaselCore['set']>[0]): void {
    this.core.set(options);
    if (options.shading !== undefined) this.look.shading = options.shading;
    if (options.zbuffer !== undefined) this.look.zbuffer = options.zbuffer;
    if (options.cull !== undefined) this.look.cull = options.cull;
  }

  /**
   * One frame up to and including `until`: with the student's stages where they
   * have one (`student`), else all on the reference. Throws StageFailed when the
   * student's stage fails.
   */
  run(student: boolean, until: StageName, edit?: Edit): Snapshot {
    const core = this.core;
    const last = STAGES.indexOf(until);
    core.beginFrame(0);
    try {
      for (let i = 0; i <= last; i++) {
        this.runStage(i, student);
        if (edit && STAGES[i] === edit.after) {
          this.frame.refresh(this.look);
          edit.edit(this.frame);
        }
      }
      return this.snapshot();
    } finally {
      core.endFrame();
      this.beat();
    }
  }

  private runStage(i: number, student: boolean): void {
    const own = student ? this.own.get(i) : undefined;
    if (!own) {
      this.core.runStage(STAGES[i]);
      return;
    }
    this.slots.set(i, own.fn, own.modules, own.exports);
    if (this.hide) {
      this.frame.refresh(this.look);
      this.hide(this.frame);
    }
    const failure = this.slots.run(this.core, i, this.look);
    if (failure) throw new StageFailed(failure.stage, failure.kind, failure.error);
  }

  private snapshot(): Snapshot {
    const f = this.frame;
    f.refresh(this.look);
    return {
      positions: f.positions.slice(),
      normals: f.normals.slice(),
      colors: f.colors.slice(),
      uvs: f.uvs.slice(),
      tangents: f.tangents.slice(),
      faceColors: f.faceColors.slice(),
      visible: f.visible.slice(),
      indices: f.indices.slice(),
      pixels: this.core.colorView(0).slice(),
      depth: f.depth ? f.depth.slice() : null,
      width: f.width,
      height: f.height,
    };
  }
}
