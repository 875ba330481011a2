// The drawing thread (docs/design.md, Threads): the page's main thread puts finished
// frames on the canvas, each exactly once, on animation frames.
//
// Frames queue in the order they were rendered (at most two: the worker has two
// buffers). Each animation frame presents the oldest one: its pixels are copied
// into the one ImageData kept here, its buffer goes back to the worker at once (so
// the worker can render the next frame meanwhile), and the copy is drawn. Both
// paths present alike and allocate nothing per frame; they differ only in where
// the pixels are read from (the worker's shared memory, or the transferred copy).
// During a benchmark frames are presented as they arrive instead (see `immediate`).
import type { FrameMessage, FramePath } from '../protocol';
import type { Renderer } from './renderer';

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
  // Frames waiting for an animation frame, oldest first: two slots, not a list
  // (whose push allocates again once shift has emptied it).
  private readonly queue: [FrameMessage | null, FrameMessage | null] = [null, null];
  private readonly listeners: PresentListener[] = [];
  private readonly waiters: Array<{ version: number; resolve: () => void }> = [];

  // The one ImageData frames are copied into (ImageData refuses shared views, and
  // wrapping each transferred buffer would make a new one per frame). Shared path:
  // the module's memory and a view of each colour buffer over it.
  private memory: SharedArrayBuffer | null = null;
  private readonly views: Array<Uint8ClampedArray | null> = [null, null];
  private image: ImageData | null = null;

  constructor(canvas: HTMLCanvasElement, renderer: Renderer) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d', { alpha: false, willReadFrequently: true })!;
    this.renderer = renderer;
    renderer.onFrame = (frame) => this.arrive(frame);
    renderer.onRestart(() => this.forget());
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
    for (let frame = this.dequeue(); frame; frame = this.dequeue()) this.present(frame);
  }

  /** The render thread was replaced: frames still queued are from the old one, and
   * its memory is gone. The picture on the canvas stays until the next frame. */
  private forget(): void {
    this.queue[0] = this.queue[1] = null;
    this.memory = null;
    this.views[0] = this.views[1] = null;
  }

  private arrive(frame: FrameMessage): void {
    if (frame.memory) {
      this.memory = frame.memory;
      this.views[0] = this.views[1] = null;
    }
    this.renderedFrames = frame.frame;
    if (this.immediate) this.present(frame);
    else this.enqueue(frame);
  }

  private tick = (): void => {
    requestAnimationFrame(this.tick);
    const frame = this.dequeue();
    if (frame) this.present(frame);
  };

  private enqueue(frame: FrameMessage): void {
    if (this.queue[1]) this.present(this.dequeue()!); // never expected: the worker has two buffers
    this.queue[this.queue[0] ? 1 : 0] = frame;
  }

  private dequeue(): FrameMessage | null {
    const frame = this.queue[0];
    this.queue[0] = this.queue[1];
    this.queue[1] = null;
    return frame;
  }

  private present(frame: FrameMessage): void {
    const start = performance.now();
    const { width, height } = frame;
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    const image = this.imageFor(width, height);
    image.data.set(frame.pixels ?? this.viewFor(frame));
    this.renderer.release(frame);
    this.context.putImageData(image, 0, 0);
    const presentMs = performance.now() - start;
    this.lastPresentMs = presentMs;
    this.presentedFrames++;
    this.last = frame;
    // Backwards, so a listener may remove itself.
    for (let i = this.listeners.length - 1; i >= 0; i--) this.listeners[i](frame, presentMs, start);
    if (this.waiters.length) this.resolveWaiters(frame.version);
  }

  /** Resolves the waiters for `version` or earlier, keeping the others in order. */
  private resolveWaiters(version: number): void {
    let kept = 0;
    for (let i = 0; i < this.waiters.length; i++) {
      const w = this.waiters[i];
      if (w.version <= version) w.resolve();
      else this.waiters[kept++] = w;
    }
    this.waiters.length = kept;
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
