// The main thread's handle on the render thread (DESIGN.md, Threads): it starts the
// worker that owns the WebAssembly pipeline, turns requests into promises, and hands
// each finished frame to whoever presents it.
//
// The message protocol is defined here, once, and imported (as types only) by the
// worker. Every request carries an id and is answered by one `reply`; frames arrive
// unasked as `frame` messages and go back, once drawn, as `release`.

import type { MeshInput, Options, Stats } from './core';
import type { ModelEntry } from './models';

// One set of names for both halves: the core's, and the options'.
export { STAGES } from './core';
export { SHADINGS, DEBUG_VIEWS, RASTERS } from './options';
export type { StageName, MeshInput } from './core';
export type { Shading, DebugView, CameraOptions } from './options';

/** What window.easel.set() takes: the core's options. */
export type SetOptions = Options;
export type FrameStats = Stats;

export interface Bounds {
  min: number[];
  max: number[];
}

export interface LoadResult {
  vertices: number;
  triangles: number;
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
  frameMs: number; // the whole frame on the render thread
  stats: FrameStats;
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
  | { method: 'load'; args: [name: string] }
  | { method: 'loadBytes'; args: [bytes: Uint8Array, label: string] }
  | { method: 'loadMesh'; args: [mesh: MeshInput] }
  | { method: 'set'; args: [options: SetOptions] }
  | { method: 'overdraw'; args: [] };

export type ToWorker =
  | { type: 'init'; id: number; wasmBase: string; pageBase: string; shared: boolean }
  | ({ type: 'call'; id: number; version: number } & WorkerCall)
  | ReleaseMessage
  | { type: 'run'; continuous: boolean };

// ---- worker -> main ---------------------------------------------------------
export type FromWorker =
  | { type: 'reply'; id: number; ok: true; value: unknown }
  | { type: 'reply'; id: number; ok: false; error: string }
  | { type: 'error'; message: string }
  | FrameMessage;

export interface OverdrawResult {
  width: number;
  height: number;
  counts: Uint16Array;
}

type Pending = { resolve: (v: any) => void; reject: (e: Error) => void };

export class Renderer {
  readonly worker: Worker;
  /** Bumped by every call that changes what a frame shows; frames carry the
   * version they were rendered at, so a caller can wait for its change to show. */
  version = 0;
  info: InitInfo | null = null;
  onFrame: (frame: FrameMessage) => void = () => {};
  onError: (message: string) => void = (message) => console.error(message);

  private nextId = 1;
  private pending = new Map<number, Pending>();
  // A frame goes back every frame: one message and one transfer list, refilled.
  private readonly releaseMessage: ReleaseMessage = { type: 'release', target: 0, pixels: null };
  private readonly releaseTransfer: Transferable[] = [];

  constructor() {
    this.worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module', name: 'render' });
    this.worker.onmessage = (event: MessageEvent<FromWorker>) => this.receive(event.data);
    this.worker.onerror = (event) => {
      const message = `render thread: ${event.message || 'failed to start'}`;
      for (const p of this.pending.values()) p.reject(new Error(message));
      this.pending.clear();
      this.onError(message);
    };
  }

  /** Loads the WebAssembly module in the worker: the shared-memory build when the
   * page is cross-origin isolated, the plain one otherwise. */
  async init(wasmBase: string, pageBase: string, shared: boolean): Promise<InitInfo> {
    const id = this.nextId++;
    const done = this.expect<InitInfo>(id);
    this.post({ type: 'init', id, wasmBase, pageBase, shared });
    this.info = await done;
    return this.info;
  }

  load(name: string): Promise<LoadResult> {
    return this.call({ method: 'load', args: [name] }, true);
  }

  loadBytes(bytes: Uint8Array, label: string): Promise<LoadResult> {
    return this.call({ method: 'loadBytes', args: [bytes, label] }, true, [bytes.buffer as ArrayBuffer]);
  }

  loadMesh(mesh: MeshInput): Promise<LoadResult> {
    // Copies, so the caller keeps its arrays (a transfer would detach them).
    return this.call({ method: 'loadMesh', args: [mesh] }, true);
  }

  set(options: SetOptions): Promise<void> {
    return this.call({ method: 'set', args: [options] }, true);
  }

  overdraw(): Promise<OverdrawResult> {
    return this.call({ method: 'overdraw', args: [] }, false);
  }

  /** Gives a presented frame's buffer back to the render thread. Transfer path: the
   * pixels go with it, and the frame no longer has them. */
  release(frame: FrameMessage): void {
    const m = this.releaseMessage;
    m.target = frame.target;
    m.pixels = frame.pixels;
    if (frame.pixels) {
      this.releaseTransfer[0] = frame.pixels.buffer;
      this.worker.postMessage(m, this.releaseTransfer);
      frame.pixels = null;
    } else {
      this.worker.postMessage(m);
    }
    m.pixels = null;
  }

  /** Continuous: render frame after frame (the frame rate is live). Otherwise the
   * worker renders only when something changed. */
  run(continuous: boolean): void {
    this.post({ type: 'run', continuous });
  }

  private call<T>(call: WorkerCall, changes: boolean, transfer: Transferable[] = []): Promise<T> {
    const id = this.nextId++;
    if (changes) this.version++;
    const done = this.expect<T>(id);
    this.worker.postMessage({ type: 'call', id, version: this.version, ...call }, transfer);
    return done;
  }

  private expect<T>(id: number): Promise<T> {
    return new Promise<T>((resolve, reject) => this.pending.set(id, { resolve, reject }));
  }

  private post(message: ToWorker): void {
    this.worker.postMessage(message);
  }

  private receive(message: FromWorker): void {
    switch (message.type) {
      case 'frame':
        this.onFrame(message);
        break;
      case 'reply': {
        const p = this.pending.get(message.id);
        if (!p) return;
        this.pending.delete(message.id);
        if (message.ok) p.resolve(message.value);
        else p.reject(new Error(message.error));
        break;
      }
      case 'error':
        this.onError(message.message);
        break;
    }
  }
}
