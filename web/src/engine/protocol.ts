// The messages between the page's main thread and the render thread (docs/design.md,
// Threads), defined once: the main thread's Renderer (renderer.ts) sends them, the
// worker (requests.ts, render-loop.ts) answers. Every request carries an id and is
// answered by one `reply`; frames arrive unasked as `frame` messages and go back,
// once drawn, as `release`.
import { STAGES, type MeshInput, type StageName, type Stats } from './core';
import type { Options } from './options';
import type { ModelEntry } from './models';
import type { LabScene } from './lab-scene';
import type { GivenModules, LocatedError } from './student-code';

export interface Bounds {
  min: number[];
  max: number[];
}

export interface LoadResult {
  vertices: number;
  triangles: number;
  /** What the loader passed over in a model file, one sentence each; [] for shapes and meshes. */
  warnings: string[];
  bounds?: Bounds;
}

export type FramePath = 'shared' | 'transfer';

export interface InitInfo {
  path: FramePath;
  width: number;
  height: number;
  variants: Record<string, string[]>;
  /** Triangle counts of the generated shapes, by name. */
  shapes: Record<string, number>;
  /** The file models in models/index.json. */
  models: ModelEntry[];
  /** The most threads the raster stage can draw on (EaselCore.availableThreads). */
  threads: number;
}

/** A finished frame, as the worker posts it. */
export interface FrameMessage {
  type: 'frame';
  frame: number; // frames rendered so far, this one included
  version: number; // the state version this frame shows (see Renderer.version)
  width: number;
  height: number;
  target: 0 | 1; // shared path: the colour buffer that holds the frame
  memory: SharedArrayBuffer | null; // shared path: sent again whenever memory grew
  offset: number; // shared path: byte offset of the colour buffer
  pixels: Uint8ClampedArray | null; // transfer path: the frame's pixels, transferred
  ms: Float64Array; // milliseconds per stage, in STAGES order
  setupMs: number; // before the stages: the scene posed, the triangle list assembled, the streams filled
  clearMs: number; // the colour, depth and overdraw buffers cleared
  handoffMs: number; // after the stages: the frame ended, its figures read, its pixels lent or copied to the page
  frameMs: number; // the whole frame on the render thread: the sum of the four above
  stats: Stats;
  student: number; // bit i set: stage STAGES[i] ran student code in this frame
  onePass: boolean; // object, world and view ran as one pass (Core.runModelView), timed in ms[view]
}

/**
 * The rows of a frame's profile, in the order they happen: the render thread's
 * setup, clear, five stages and hand-off, which sum to its frame time, and the
 * page's presenting.
 */
export const PROFILE_ROWS = ['setup', 'clear', ...STAGES, 'hand-off', 'present'] as const;

/** A frame's milliseconds in each of PROFILE_ROWS, into `out` (no allocation: the profiler and the benchmark call it every frame). */
export function profileOf(frame: FrameMessage, presentMs: number, out: Float64Array): Float64Array {
  out[0] = frame.setupMs;
  out[1] = frame.clearMs;
  out.set(frame.ms, 2);
  out[2 + STAGES.length] = frame.handoffMs;
  out[3 + STAGES.length] = presentMs;
  return out;
}

// ---- main -> worker ---------------------------------------------------------
/** A presented frame's buffer going back: shared, the colour buffer it was in;
 * transfer, its pixels (transferred back, to be rendered into again). */
export interface ReleaseMessage {
  type: 'release';
  target: 0 | 1;
  pixels: Uint8ClampedArray | null;
}

export type WorkerCall =
  | { method: 'load'; args: [name: string, tessellation?: number] }
  | { method: 'loadBytes'; args: [bytes: Uint8Array, label: string] }
  | { method: 'loadMesh'; args: [mesh: MeshInput] }
  // A lab's scene (lab-scene.ts): its shape shown by several objects, posed before every frame.
  | { method: 'loadScene'; args: [scene: LabScene] }
  | { method: 'set'; args: [options: Options] }
  | { method: 'overdraw'; args: [] }
  // Student stages (stage-slots.ts): compile and use, back to the reference, the
  // contract check on or off, and one frame each way for the compare view.
  | { method: 'setCode'; args: [stage: StageName, source: string, helpers: string, given: GivenModules] }
  | { method: 'useReference'; args: [stage: StageName] }
  | { method: 'setContract'; args: [on: boolean] }
  | { method: 'compare'; args: [] }
  // A function the student's stage module exports, called with structured-cloneable
  // arguments under the watchdog (lab 5's orbit): see StudentCallReply.
  | { method: 'studentCall'; args: [stage: StageName, name: string, input: unknown[]] }
  | { method: 'error'; args: [] }
  // The pixel inspector: the story of one pixel of the frame shown (pixel-story.ts).
  | { method: 'inspect'; args: [x: number, y: number] };

/** The model a restarted render thread loads again: by name, or the very bytes or mesh. */
export type ModelSource =
  | { kind: 'load'; name: string; tessellation?: number }
  | { kind: 'loadBytes'; bytes: Uint8Array; label: string }
  | { kind: 'loadMesh'; mesh: MeshInput }
  | { kind: 'loadScene'; scene: LabScene };

/** What a render thread started again after a runaway stage takes over (student.ts). */
export interface RestoreState {
  version: number;
  options: Options;
  model: ModelSource | null;
  continuous: boolean;
  contract: boolean;
}

export type ToWorker =
  | {
      type: 'init';
      id: number;
      wasmBase: string;
      pageBase: string;
      shared: boolean;
      /** Where the render thread notes which stage runs student code (stage-watch.ts); null without shared memory. */
      watch: SharedArrayBuffer | null;
      /** A restart: the state to take over, before the first frame. */
      restore: RestoreState | null;
      /** A standby: load and take over the state, then wait for 'start' to render. */
      hold?: boolean;
    }
  // A standby taking over: the options as they are now (they may have changed since
  // it was made), and the version its frames show.
  | { type: 'start'; restore: RestoreState }
  | ({ type: 'call'; id: number; version: number } & WorkerCall)
  | ReleaseMessage
  | { type: 'run'; continuous: boolean };

// ---- worker -> main ---------------------------------------------------------
export type FromWorker =
  | { type: 'reply'; id: number; ok: true; value: unknown }
  | { type: 'reply'; id: number; ok: false; error: string }
  | { type: 'error'; message: string }
  // A student stage threw or failed the contract check; it is on the reference again.
  | StageErrorMessage
  | FrameMessage;

export interface StageErrorMessage {
  type: 'stage-error';
  stage: StageName;
  kind: 'runtime' | 'contract';
  error: LocatedError;
}

/** What studentCall answers: the function's result, or where it threw; null when the
 * stage runs no student code or its module exports no function of that name. */
export type StudentCallReply = { ok: true; value: unknown } | { ok: false; error: LocatedError } | null;

/** What setCode answers: compiled and in use from the next frame, or where it failed. */
export type SetCodeReply = { ok: true } | { ok: false; error: LocatedError };

/** Both pictures of a compare, RGBA8, and the stage times of each frame. */
export interface CompareReply {
  width: number;
  height: number;
  student: Uint8ClampedArray;
  reference: Uint8ClampedArray;
  studentStages: Record<string, number>;
  referenceStages: Record<string, number>;
  /** Stages that ran student code in the student frame. */
  studentMask: number;
}

/** The error of a frame against the exact reference (docs/design.md, Correctness and error):
 * the share of pixels whose coverage differs, the largest and mean colour difference
 * per channel (0..255), PSNR in dB, and pixels where a farther triangle won (-1 when
 * the variant cannot show which triangle won). */
export interface ErrorFigures {
  coverage: number;
  maxDiff: number;
  meanDiff: number;
  psnr: number;
  depthOrder: number;
}

export interface OverdrawResult {
  width: number;
  height: number;
  counts: Uint16Array;
}
