// What the student-code panel asks of the engine, and what the engine tells it.
// The panel (web/src/panel/) edits, saves and shows; the engine compiles and runs
// the code in the render worker (student-host.ts, or the labs' runner). This
// interface is the whole of what passes between them. Every stage can be replaced
// (core.ts, STAGES); a problem in the student's code is a LocatedError.
import type { StageName } from './core';
import type { GivenModules, LocatedError } from './student-code';

export type StageResult = { ok: true } | { ok: false; error: LocatedError };

/** Something the engine reports without being asked. */
export type HostEvent =
  // A stage threw while running, or failed the contract check after it ran. The
  // stage is back on the reference; the student's code is not touched.
  | { type: 'stage-error'; stage: StageName; error: LocatedError; kind: 'runtime' | 'contract' }
  // A stage ran too long (an endless loop, or a frame over 2 s): the render worker
  // was stopped and started again, and every stage is on the reference.
  | { type: 'runaway'; stage: StageName; ms: number }
  // Milliseconds per stage of the latest frame, and which stages ran student code.
  | {
      type: 'profile';
      stages: Record<string, number>;
      student: StageName[];
      onePass: boolean;
      fps: number;
      threads: number; // the raster stage's
    };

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
  /** Compiles `source` (an ES module whose default export is the stage) and runs it
   * from the next frame on. It may import `helpers` as './helpers.js' and each of
   * `given`, the page's read-only modules, by its file name (none on the demo). */
  setCode(stage: StageName, source: string, helpers: string, given?: GivenModules): Promise<StageResult>;
  /** Puts a stage back on the reference. */
  useReference(stage: StageName): void;
  /** Which stages run student code now. */
  active(): StageName[];
  /** The contract check after each student stage (on by default; off for speed runs). */
  setContractCheck(on: boolean): void;
  /** One frame with the student's stages and one with the reference, side by side. */
  compare(): Promise<ComparePictures>;
  on(listener: (event: HostEvent) => void): () => void;
}
