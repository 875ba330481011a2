// The render thread's loop (docs/design.md, Threads): it decides when to render, runs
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
// Stage slots: each stage runs its reference, or a student's function
// (stage-slots.ts). A student stage that throws or fails the contract check ends
// its frame unfinished: that frame is not presented, the stage is on the reference
// again, the main thread hears why, and the next frame follows at once.
//
// Versions: every change the main thread asks for carries a state version, and
// each frame is tagged with the newest version whose changes are all applied, so
// the main thread can wait for its change to show. A steady frame allocates
// nothing here (house rule 1): one message object, refilled, with the stage times
// in a typed array (doubles stored in place); one transfer list; the pixel arrays
// come back to be reused; views are made again only when a buffer moved.
import { STAGES, type EaselCore } from '../core';
import { Canvas2DRaster } from '../baselines/canvas2d-raster';
import type { SceneClock } from '../lab-scene';
import type { CompareReply, ErrorFigures, FrameMessage, FramePath, StageErrorMessage } from '../protocol';
import type { DepthMode, Options } from '../options';
import { WebGL2Raster } from '../baselines/webgl2-raster';
import type { FrameLook, StageFailure, StageSlots } from './stage-slots';

const RASTER = STAGES.indexOf('raster');
const SCREEN = STAGES.indexOf('screen');
const VIEW = STAGES.indexOf('view');

export interface WorkerScope {
  postMessage(message: unknown, transfer?: Transferable[]): void;
}

export function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

export class RenderLoop {
  /** What the raster slot must know when it runs the Canvas 2D variant; kept by
   * the requests (requests.ts) as options change. Background: RGBA8 as stored. */
  readonly look = { raster: 'halfspace', shading: 'gouraud', background: 0xff2a2420, depth: 'reversed' as DepthMode };
  /** What a student stage's frame says of the options: the values the core uses. */
  readonly frameLook: FrameLook = { shading: 'gouraud', zbuffer: true, cull: true };
  readonly slots: StageSlots;
  private depthSet: DepthMode = 'standard'; // the core's own default

  private core: EaselCore | null = null;
  private path: FramePath = 'transfer';
  private readonly scope: WorkerScope;
  private readonly canvas2d = new Canvas2DRaster();
  private readonly webgl2 = new WebGL2Raster();
  /** A lab's moving scene, posed before each frame (requests.ts sets it). */
  scene: SceneClock | null = null;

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
    setupMs: 0,
    clearMs: 0,
    handoffMs: 0,
    frameMs: 0,
    stats: null!,
    student: 0,
    onePass: false,
  };
  // Frames drawn for an answer rather than to be shown (the compare view, the
  // error figures), run in order at the next free buffer.
  private readonly jobs: Array<(target: 0 | 1) => void> = [];

  // Frames are started from a message-channel task rather than a timer: no
  // clamping, and requests that arrive meanwhile are handled between frames.
  private readonly channel = new MessageChannel();
  private scheduled = false;

  constructor(scope: WorkerScope, slots: StageSlots) {
    this.scope = scope;
    this.slots = slots;
    this.channel.port1.onmessage = this.tick;
  }

  /** One frame with the student stages and one with every stage on the reference. */
  compare(): Promise<CompareReply> {
    return this.job((target) => this.answerCompare(target));
  }

  /** The error of the frame as drawn now (student stages and raster variant as
   * they are) against the exact reference; null in wireframe, which has none. */
  error(): Promise<ErrorFigures | null> {
    return this.job((target) => this.measureError(target));
  }

  /** The pixel inspector's frames (inspect-frame.ts): `first` into a buffer the page
   * does not hold, then the frame drawn again there as it is shown (or, with
   * `reference`, with every stage on the reference), not presented, then `read` of
   * what it left. */
  inspect<T>(first: (target: 0 | 1) => void, read: () => T, reference = false): Promise<T> {
    return this.job((target) => {
      first(target);
      if (reference) this.runFrame(target, true);
      else this.pictureOrThrow(target, 'inspect');
      return read();
    });
  }

  private job<T>(run: (target: 0 | 1) => T): Promise<T> {
    return new Promise((resolve, reject) => {
      this.jobs.push((target) => {
        try {
          resolve(run(target));
        } catch (error) {
          reject(error instanceof Error ? error : new Error(messageOf(error)));
        }
      });
      this.schedule();
    });
  }

  /** Starts rendering with the pipeline, once it is loaded. */
  start(core: EaselCore, path: FramePath): void {
    this.core = core;
    this.depthSet = 'standard';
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
  deferSize(options: Options, version: number): Options {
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
    if (this.jobs.length) {
      const target = this.freeTarget();
      if (target === null) return; // a release will schedule the next frame
      this.jobs.shift()!(target);
      this.schedule();
      return;
    }
    const version = this.appliedVersion();
    if (this.failed === version) return;
    if (!this.continuous && this.renderedVersion === version) return;
    const target = this.freeTarget();
    if (target === null) return; // a release will schedule the next frame
    try {
      if (!this.render(target, version)) {
        this.schedule(); // the frame was given up: the next one runs on the reference
        return;
      }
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

  /**
   * Runs every stage of one frame into colour buffer `target`, each one call
   * (house rule 3) and timed into the message's `ms`: a student's function where a
   * slot has one (unless `reference`), the Canvas 2D raster when it is selected,
   * else the C++ reference. A failed student stage ends the frame there: its
   * failure is returned, and the frame is not to be shown.
   */
  private runFrame(target: 0 | 1, reference: boolean, start = performance.now()): StageFailure | null {
    if (this.look.raster === 'webgl2') return this.runWebGL2Frame(target);
    const c = this.core!;
    const m = this.message;
    const slots = this.slots;
    this.setDepth();
    c.beginFrame(target);
    m.student = 0;
    let last = -1; // the last stage that ran student code
    let t = performance.now(); // each stage's time runs from the end of the one before
    m.clearMs = c.clearMs();
    m.setupMs = t - start - m.clearMs;
    // With the reference in object, world and view, they run as one pass: one
    // model-view transform per object, composed in double (docs/design.md). The
    // reference frame of a compare is split as the student's is, so that the two
    // profiles compare stage with stage.
    m.onePass = !this.studentBeforeScreen();
    try {
      if (m.onePass) {
        c.runModelView();
        m.ms.fill(0, 0, VIEW);
        const now = performance.now();
        m.ms[VIEW] = now - t;
        t = now;
      }
      for (let i = m.onePass ? VIEW + 1 : 0; i < STAGES.length; i++) {
        if (!reference && slots.has(i)) {
          m.student |= 1 << i;
          last = i;
          const failure = slots.run(c, i, this.frameLook);
          if (failure) {
            c.endFrame();
            return failure;
          }
        } else if (i === RASTER && this.look.raster === 'canvas2d')
          this.canvas2d.draw(c, target, this.look.shading, this.look.background);
        else c.runStage(STAGES[i]);
        const now = performance.now();
        m.ms[i] = now - t;
        t = now;
      }
    } catch (error) {
      // A reference stage failed. After a student stage with the contract check
      // off it was most likely handed a broken frame: that is the student's stage
      // failing, and it goes back to the reference like any other failure.
      try {
        c.endFrame();
      } catch {
        // the frame is over either way
      }
      if (last < 0 || slots.contract) throw error;
      const stage = STAGES[last];
      slots.clear(last);
      return {
        stage,
        kind: 'contract',
        error: {
          message: `a later stage failed after your ${stage} stage, which ran with the contract check off: ${messageOf(error)}`,
        },
      };
    }
    c.endFrame();
    return null;
  }

  /** Whether object, world or view runs a student's code. */
  /** The depth asked for (look.depth) while the screen and raster stages are the
   * reference's; the standard depth while either is a student's, whose code writes
   * and tests depth the way lab 7 teaches it. The reference frame of a compare draws
   * with the student frame's form, so that the two pictures differ by the code alone. */
  private setDepth(): void {
    const student = this.slots.has(SCREEN) || this.slots.has(RASTER);
    const depth = student ? 'standard' : this.look.depth;
    if (depth === this.depthSet) return;
    this.core!.set({ depth });
    this.depthSet = depth;
  }

  private studentBeforeScreen(): boolean {
    for (let i = 0; i <= VIEW; i++) if (this.slots.has(i)) return true;
    return false;
  }

  /** A frame drawn whole by WebGL2: its time is all the raster stage's, read-back included. */
  private runWebGL2Frame(target: 0 | 1): null {
    const m = this.message;
    m.student = 0;
    m.onePass = false;
    m.ms.fill(0);
    m.setupMs = m.clearMs = 0;
    const t = performance.now();
    this.webgl2.draw(this.core!, target, this.frameLook, this.look.background);
    m.ms[RASTER] = performance.now() - t;
    return null;
  }

  /** Renders and posts one frame; false when a student stage failed and it was given up. */
  private render(target: 0 | 1, version: number): boolean {
    const c = this.core!;
    const m = this.message;
    const start = performance.now();
    this.scene?.pose(c);
    const failure = this.runFrame(target, false, start);
    if (failure) {
      this.reportFailure(failure);
      return false;
    }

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
      this.closeFrameTimes(start);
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
      this.closeFrameTimes(start);
      this.transfer[0] = pixels.buffer;
      this.scope.postMessage(m, this.transfer);
    }
    m.pixels = null;
    this.answerAfterFrame();
    return true;
  }

  /** The frame's time, and its hand-off: what followed the last stage, so that the rows sum to the frame. */
  private closeFrameTimes(start: number): void {
    const m = this.message;
    m.frameMs = performance.now() - start;
    let before = m.setupMs + m.clearMs;
    for (let i = 0; i < m.ms.length; i++) before += m.ms[i];
    m.handoffMs = m.frameMs - before;
  }

  private reportFailure(failure: StageFailure): void {
    const message: StageErrorMessage = { type: 'stage-error', ...failure };
    this.scope.postMessage(message);
  }

  /** A compare: a frame with the student stages, then one all reference, in the
   * same buffer; neither is presented. */
  private answerCompare(target: 0 | 1): CompareReply {
    const c = this.core!;
    const times = (): Record<string, number> => Object.fromEntries(STAGES.map((s, i) => [s, this.message.ms[i]]));
    const student = this.pictureOrThrow(target, 'compare');
    const studentMask = this.message.student;
    const studentStages = times();
    this.runFrame(target, true);
    return {
      width: c.width,
      height: c.height,
      student,
      reference: c.colorView(target).slice(),
      studentStages,
      referenceStages: times(),
      studentMask,
    };
  }

  /**
   * The frame as drawn now, against the exact reference of the scene with the
   * shading asked for (the Canvas 2D variant lights per-pixel modes per vertex and
   * sorts instead of testing depth: its reference is still the true picture). The
   * depth-order figures need the same frame in the 'triangles' view, which the
   * Canvas 2D variant cannot draw; its figures leave them out.
   */
  private measureError(target: 0 | 1): ErrorFigures | null {
    const c = this.core!;
    if (this.look.shading === 'wireframe') return null;
    const picture = this.pictureOrThrow(target, 'error');
    let ids: Uint8ClampedArray | undefined;
    if (this.look.raster !== 'canvas2d') {
      const debug = c.debug;
      c.set({ debug: 'triangles' });
      try {
        ids = this.pictureOrThrow(target, 'error');
      } finally {
        c.set({ debug });
      }
    }
    const drawn = { shading: this.frameLook.shading as Options['shading'], zbuffer: this.frameLook.zbuffer };
    c.set({
      shading: this.look.shading as Options['shading'],
      zbuffer: drawn.zbuffer || this.look.raster === 'canvas2d',
    });
    try {
      c.referenceRender();
    } finally {
      c.set(drawn);
    }
    const { coverage, maxDiff, meanDiff, psnr, depthOrder } = c.pictureError(picture, ids);
    return { coverage, maxDiff, meanDiff, psnr, depthOrder };
  }

  /** A copy of one frame drawn as it is shown, or the reason its student stage failed. */
  private pictureOrThrow(target: 0 | 1, what: string): Uint8ClampedArray {
    const c = this.core!;
    let failure: StageFailure | null;
    try {
      failure = this.runFrame(target, false);
    } catch (error) {
      throw new Error(`${what} failed: ${messageOf(error)}`);
    }
    if (failure) {
      this.reportFailure(failure);
      const where = failure.error.line !== undefined ? ` (line ${failure.error.line})` : '';
      throw new Error(`your ${failure.stage} stage failed${where}: ${failure.error.message}`);
    }
    return c.colorView(target).slice();
  }

  /** Colour buffer `target`, viewed in place; the view is made again only when the
   * buffer moved (a new size, or memory that grew). */
  private colorView(target: 0 | 1): Uint8ClampedArray {
    const c = this.core!;
    const view = this.colorViews[target];
    if (
      view &&
      view.buffer === c.memory &&
      view.byteOffset === c.colorAddress(target) &&
      view.length === c.width * c.height * 4
    ) {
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
