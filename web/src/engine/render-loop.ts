// The render thread's loop (DESIGN.md, Threads): it decides when to render, runs
// the stages of each frame in order, and hands finished frames to the main thread,
// which draws each one once and gives its buffer back.
//
// Two ways to hand a frame over:
// - shared: the module's memory is a SharedArrayBuffer the main thread can read.
//   Frames alternate between colour buffers 0 and 1 (double buffering); the main
//   thread copies the finished one out and releases it.
// - transfer: plain memory. The finished frame is copied into one of two pixel
//   arrays that travel to the main thread and back by transfer.
// Either way a buffer the main thread holds is never rendered into.
//
// Versions: every change the main thread asks for carries a state version, and
// each frame is tagged with the newest version whose changes are all applied, so
// the main thread can wait for its change to show. A steady frame allocates
// nothing here (house rule 1): one message object, refilled, with the stage times
// in a typed array (doubles stored in place); one transfer list; the pixel arrays
// come back to be reused; views are made again only when a buffer moved.
import type { EaselCore } from './core';
import { Canvas2DRaster } from './canvas2d-raster';
import { STAGES, type FrameMessage, type FramePath, type SetOptions } from './renderer';

export interface WorkerScope {
  postMessage(message: unknown, transfer?: Transferable[]): void;
}

export function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

export class RenderLoop {
  /** What the raster slot must know when it runs the Canvas 2D variant; kept by
   * the requests (requests.ts) as options change. Background: RGBA8 as stored. */
  readonly look = { raster: 'halfspace', shading: 'gouraud', background: 0xff2a2420 };

  private core: EaselCore | null = null;
  private path: FramePath = 'transfer';
  private readonly scope: WorkerScope;
  private readonly canvas2d = new Canvas2DRaster();

  // Pacing.
  private continuous = true;
  private latestVersion = 0; // the last state version received
  private readonly unfinished: number[] = []; // versions of changes not applied yet, in order
  private renderedVersion = -1; // the version the last frame showed
  private renderedFrames = 0;
  private failed = -1; // the version at which rendering threw; retried on the next change
  private readonly afterFrame: Array<{ version: number; run: (error?: string) => void }> = [];

  // Buffers.
  private readonly held: [boolean, boolean] = [false, false]; // shared: colour buffer held by main
  private nextTarget: 0 | 1 = 0;
  // Transfer: the pixel arrays back from the main thread, waiting to be reused.
  // Two fixed slots rather than a list, whose push would allocate after a pop emptied it.
  private readonly spare: [Uint8ClampedArray | null, Uint8ClampedArray | null] = [null, null];
  private inFlight = 0; // transfer: frames posted and not yet released
  private sentMemory: ArrayBufferLike | null = null; // shared: the memory the main thread has
  private readonly colorViews: Array<Uint8ClampedArray | null> = [null, null];
  private readonly transfer: Transferable[] = [];
  // Shared path: a new size reallocates the colour buffers, so it waits until the
  // main thread holds neither of them (no frames are rendered meanwhile).
  private pendingSize: { width?: number; height?: number; version: number } | null = null;

  private readonly message: FrameMessage = {
    type: 'frame',
    frame: 0,
    version: 0,
    width: 0,
    height: 0,
    target: 0,
    memory: null,
    offset: 0,
    pixels: null,
    ms: new Float64Array(STAGES.length),
    frameMs: 0,
    stats: null!,
  };

  // Frames are started from a message-channel task rather than a timer: no
  // clamping, and requests that arrive meanwhile are handled between frames.
  private readonly channel = new MessageChannel();
  private scheduled = false;

  constructor(scope: WorkerScope) {
    this.scope = scope;
    this.channel.port1.onmessage = this.tick;
  }

  /** Starts rendering with the pipeline, once it is loaded. */
  start(core: EaselCore, path: FramePath): void {
    this.core = core;
    this.path = path;
    this.schedule();
  }

  /** Continuous: frame after frame. Otherwise only when something changed. */
  run(continuous: boolean): void {
    this.continuous = continuous;
    this.schedule();
  }

  /** The main thread is done with a frame: its colour buffer, or its pixels, are free. */
  release(target: 0 | 1, pixels: Uint8ClampedArray | null): void {
    if (this.path === 'shared') this.held[target] = false;
    else {
      this.inFlight--;
      if (pixels) {
        if (!this.spare[0]) this.spare[0] = pixels;
        else if (!this.spare[1]) this.spare[1] = pixels;
      }
    }
    this.schedule();
  }

  /** A change tagged `version` arrived. */
  received(version: number): void {
    this.latestVersion = Math.max(this.latestVersion, version);
  }

  /** A change that takes a while (a load) began: until `finish`, frames show the state before it. */
  begin(version: number): void {
    this.unfinished.push(version);
  }

  finish(version: number): void {
    this.unfinished.splice(this.unfinished.indexOf(version), 1);
    this.changed();
  }

  /** The state changed: render it, even if the last frame failed. */
  changed(): void {
    this.failed = -1;
    this.schedule();
  }

  /** Runs `run` once a frame showing `version` is rendered; with an error message
   * instead when rendering failed. */
  whenRendered(version: number, run: (error?: string) => void): void {
    if (this.renderedVersion >= version) run();
    else {
      this.afterFrame.push({ version, run });
      this.schedule();
    }
  }

  /** Shared path: takes a new size out of `options` while the main thread holds a
   * colour buffer, to be applied once it holds neither. */
  deferSize(options: SetOptions, version: number): SetOptions {
    if (this.path !== 'shared' || (options.width === undefined && options.height === undefined)) return options;
    if (!this.pendingSize && !this.held[0] && !this.held[1]) return options;
    const { width, height, ...rest } = options;
    if (!this.pendingSize) {
      this.pendingSize = { version };
      this.unfinished.push(version);
      this.unfinished.sort((a, b) => a - b);
    }
    if (width !== undefined) this.pendingSize.width = width;
    if (height !== undefined) this.pendingSize.height = height;
    return rest;
  }

  private schedule(): void {
    if (this.scheduled || !this.core) return;
    this.scheduled = true;
    this.channel.port2.postMessage(0);
  }

  private tick = (): void => {
    this.scheduled = false;
    if (!this.core) return;
    if (this.pendingSize && !this.applySize()) return;
    const version = this.appliedVersion();
    if (this.failed === version) return;
    if (!this.continuous && this.renderedVersion === version) return;
    const target = this.freeTarget();
    if (target === null) return; // a release will schedule the next frame
    try {
      this.render(target, version);
    } catch (error) {
      this.failed = version;
      const message = `frame failed: ${messageOf(error)}`;
      this.scope.postMessage({ type: 'error', message });
      this.answerAfterFrame(message);
      return;
    }
    this.schedule();
  };

  /** Frames may be tagged with this version: every change up to it is applied. */
  private appliedVersion(): number {
    return this.unfinished.length ? this.unfinished[0] - 1 : this.latestVersion;
  }

  private freeTarget(): 0 | 1 | null {
    if (this.path === 'transfer') return this.inFlight < 2 ? 0 : null;
    if (!this.held[this.nextTarget]) return this.nextTarget;
    const other = (1 - this.nextTarget) as 0 | 1;
    return this.held[other] ? null : other;
  }

  private render(target: 0 | 1, version: number): void {
    const c = this.core!;
    const m = this.message;
    const start = performance.now();
    // Each stage is one call on the whole frame (house rule 3). The raster slot
    // runs the Canvas 2D variant when it is selected.
    c.beginFrame(target);
    let t = performance.now(); // each stage's time runs from the end of the one before
    for (let i = 0; i < STAGES.length; i++) {
      const stage = STAGES[i];
      if (stage === 'raster' && this.look.raster === 'canvas2d') this.canvas2d.draw(c, target, this.look.shading, this.look.background);
      else c.runStage(stage);
      const now = performance.now();
      m.ms[i] = now - t;
      t = now;
    }
    c.endFrame();

    this.renderedFrames++;
    this.renderedVersion = version;
    m.frame = this.renderedFrames;
    m.version = version;
    m.width = c.width;
    m.height = c.height;
    m.target = target;
    m.stats = c.stats(); // the same object every frame
    const view = this.colorView(target);
    if (this.path === 'shared') {
      this.held[target] = true;
      this.nextTarget = (1 - target) as 0 | 1;
      const memory = c.memory;
      m.memory = memory !== this.sentMemory ? (memory as SharedArrayBuffer) : null;
      this.sentMemory = memory;
      m.offset = view.byteOffset;
      m.pixels = null;
      m.frameMs = performance.now() - start;
      this.scope.postMessage(m);
    } else {
      const slot = this.spare[0] ? 0 : 1;
      let pixels = this.spare[slot];
      this.spare[slot] = null;
      if (!pixels || pixels.length !== view.length) pixels = new Uint8ClampedArray(view.length);
      pixels.set(view);
      this.inFlight++;
      m.memory = null;
      m.offset = 0;
      m.pixels = pixels;
      m.frameMs = performance.now() - start;
      this.transfer[0] = pixels.buffer;
      this.scope.postMessage(m, this.transfer);
    }
    m.pixels = null;
    this.answerAfterFrame();
  }

  /** Colour buffer `target`, viewed in place; the view is made again only when the
   * buffer moved (a new size, or memory that grew). */
  private colorView(target: 0 | 1): Uint8ClampedArray {
    const c = this.core!;
    const view = this.colorViews[target];
    if (view && view.buffer === c.memory && view.byteOffset === c.module._easel_color_buffer(target) && view.length === c.width * c.height * 4) {
      return view;
    }
    return (this.colorViews[target] = c.colorView(target));
  }

  private answerAfterFrame(error?: string): void {
    const waiting = this.afterFrame;
    for (let i = 0; i < waiting.length; ) {
      if (error || waiting[i].version <= this.renderedVersion) waiting.splice(i, 1)[0].run(error);
      else i++;
    }
  }

  /** Applies a deferred size once both buffers are free; false while it waits. */
  private applySize(): boolean {
    if (this.held[0] || this.held[1]) return false;
    const { width, height, version } = this.pendingSize!;
    this.pendingSize = null;
    this.unfinished.splice(this.unfinished.indexOf(version), 1);
    try {
      this.core!.set({ width, height });
    } catch (error) {
      this.scope.postMessage({ type: 'error', message: `size not applied: ${messageOf(error)}` });
    }
    return true;
  }
}
