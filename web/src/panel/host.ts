// What the student-code panel asks of the engine, and what the engine tells it.
// The panel (web/src/panel/) edits, saves and shows; the engine (web/src/engine/)
// compiles and runs the code in the render worker. This interface is the whole
// of what passes between them.

/** The stages a student can replace, in pipeline order. */
export const SWAPPABLE = ['object', 'world', 'view', 'screen', 'raster'] as const;
export type SwappableStage = (typeof SWAPPABLE)[number];

/** Where a problem is in the student's source: line and column count from 1. */
export interface CodeError {
  message: string;
  line?: number;
  column?: number;
}

export type StageResult = { ok: true } | { ok: false; error: CodeError };

/** Something the engine reports without being asked. */
export type HostEvent =
  // A stage threw while running, or failed the contract check after it ran. The
  // stage is back on the reference; the student's code is not touched.
  | { type: 'stage-error'; stage: SwappableStage; error: CodeError; kind: 'runtime' | 'contract' }
  // A stage ran too long (an endless loop, or a frame over 2 s): the render worker
  // was stopped and started again, and every stage is on the reference.
  | { type: 'runaway'; stage: SwappableStage; ms: number }
  // Milliseconds per stage of the latest frame, and which stages ran student code.
  | { type: 'profile'; stages: Record<string, number>; student: SwappableStage[]; fps: number };

export interface ComparePictures {
  width: number;
  height: number;
  student: ImageData;
  reference: ImageData;
  /** Differing pixels in red on a dimmed reference. */
  heat: ImageData;
  differing: number;
  /** Stage milliseconds of the reference frame, for the profiler's second row. */
  referenceStages: Record<string, number>;
}

export interface StageHost {
  /** Compiles `source` (an ES module whose default export is the stage) and runs it from the next frame on. */
  setCode(stage: SwappableStage, source: string, helpers: string): Promise<StageResult>;
  /** Puts a stage back on the reference. */
  useReference(stage: SwappableStage): void;
  /** Which stages run student code now. */
  active(): SwappableStage[];
  /** The contract check after each student stage (on by default; off for speed runs). */
  setContractCheck(on: boolean): void;
  /** One frame with the student's stages and one with the reference, side by side. */
  compare(): Promise<ComparePictures>;
  on(listener: (event: HostEvent) => void): () => void;
}

// ---- Added with the panel ------------------------------------------------

/**
 * A CodeError may say which module it is in: the stage's own source (the default)
 * or the helpers module it imports as './helpers.js'. Line and column then count
 * in that module's text, so the panel marks the right tab.
 */
export interface ModuleCodeError extends CodeError {
  module?: 'stage' | 'helpers';
}
