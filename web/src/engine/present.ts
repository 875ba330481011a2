// The drawing thread (DESIGN.md, Threads): the page's main thread puts finished
// frames on the canvas, each exactly once, on animation frames.
//
// Frames queue in the order they were rendered (at most two: the worker has two
// buffers). Each animation frame presents the oldest one and gives its buffer back
// at once, so the worker can render the next while this one is on screen.
// During a benchmark frames are presented as they arrive instead (see `immediate`).
import type { FrameMessage, FramePath, Renderer } from './renderer';

export type PresentListener = (frame: FrameMessage, presentMs: number, time: number) => void;

export class Presenter {
  readonly canvas: HTMLCanvasElement;
  readonly context: CanvasRenderingContext2D;
  path: FramePath = 'transfer';
  /** Frames put on the canvas so far. */
  presentedFrames = 0;
  /** The newest frame number the render thread reported. */
  renderedFrames = 0;
  /** The frame on the canvas now (its stats and timings; its pixels are gone). */
  last: FrameMessage | null = null;
  lastPresentMs = 0;
  /** Present on arrival rather than on the next animation frame. */
  immediate = false;

  private readonly renderer: Renderer;
  private readonly queue: FrameMessage[] = [];
  private readonly listeners: PresentListener[] = [];
  private waiters: Array<{ version: number; resolve: () => void }> = [];

  // Shared path: the module's memory, a view of each colour buffer over it, and
  // the one ImageData they are copied into (ImageData refuses shared views).
  private memory: SharedArrayBuffer | null = null;
  private readonly views: Array<Uint8ClampedArray | null> = [null, null];
  private image: ImageData | null = null;

  constructor(canvas: HTMLCanvasElement, renderer: Renderer) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d', { alpha: false, willReadFrequently: true })!;
    this.renderer = renderer;
    renderer.onFrame = (frame) => this.arrive(frame);
    requestAnimationFrame(this.tick);
  }

  /** Calls `listener` after each frame is put on the canvas; returns a function
   * that stops it. */
  onPresent(listener: PresentListener): () => void {
    this.listeners.push(listener);
    return () => {
      const i = this.listeners.indexOf(listener);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  /** Resolves once a frame showing state `version` (or later) is on the canvas. */
  whenPresented(version: number): Promise<void> {
    if (this.last && this.last.version >= version) return Promise.resolve();
    return new Promise((resolve) => this.waiters.push({ version, resolve }));
  }

  /** Presents whatever is queued now (used when a benchmark starts). */
  flush(): void {
    while (this.queue.length) this.present(this.queue.shift()!);
  }

  private arrive(frame: FrameMessage): void {
    if (frame.memory) {
      this.memory = frame.memory;
      this.views[0] = this.views[1] = null;
    }
    this.renderedFrames = frame.frame;
    if (this.immediate) this.present(frame);
    else this.queue.push(frame);
  }

  private tick = (): void => {
    requestAnimationFrame(this.tick);
    const frame = this.queue.shift();
    if (frame) this.present(frame);
  };

  private present(frame: FrameMessage): void {
    const start = performance.now();
    const { width, height } = frame;
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    if (frame.buffer) {
      // Transfer path: the buffer is ours until we send it back; wrap it, draw it.
      this.context.putImageData(new ImageData(new Uint8ClampedArray(frame.buffer), width, height), 0, 0);
      this.renderer.release(frame);
    } else {
      // Shared path: copy out of the worker's memory, release, then draw.
      const image = this.imageFor(width, height);
      image.data.set(this.viewFor(frame));
      this.renderer.release(frame);
      this.context.putImageData(image, 0, 0);
    }
    const presentMs = performance.now() - start;
    this.lastPresentMs = presentMs;
    this.presentedFrames++;
    this.last = frame;
    // Backwards, so a listener may remove itself.
    for (let i = this.listeners.length - 1; i >= 0; i--) this.listeners[i](frame, presentMs, start);
    if (this.waiters.length) {
      const ready = this.waiters.filter((w) => w.version <= frame.version);
      if (ready.length) {
        this.waiters = this.waiters.filter((w) => w.version > frame.version);
        for (const w of ready) w.resolve();
      }
    }
  }

  private imageFor(width: number, height: number): ImageData {
    if (!this.image || this.image.width !== width || this.image.height !== height) {
      this.image = new ImageData(width, height);
    }
    return this.image;
  }

  private viewFor(frame: FrameMessage): Uint8ClampedArray {
    const length = frame.width * frame.height * 4;
    let view = this.views[frame.target];
    if (!view || view.byteOffset !== frame.offset || view.length !== length) {
      view = new Uint8ClampedArray(this.memory!, frame.offset, length);
      this.views[frame.target] = view;
    }
    return view;
  }
}
