// The main thread's handle on the render thread (docs/design.md, Threads): it starts the
// worker that owns the WebAssembly pipeline, turns requests into promises, and hands
// each finished frame to whoever presents it.
//
// When a student's stage runs away, the render thread is replaced (restart): the
// new one takes over the model, options and camera kept here, so the page never
// has to say them again.
//
// The message protocol is in protocol.ts; everything in it is exported from here
// too, so the page imports one module.

import type { MeshInput, StageName } from '../core';
import type { LabScene } from '../lab-scene';
import type {
  CompareReply,
  ErrorFigures,
  FromWorker,
  FrameMessage,
  InitInfo,
  LoadResult,
  ModelSource,
  OverdrawResult,
  ReleaseMessage,
  RestoreState,
  SetCodeReply,
  StageErrorMessage,
  StudentCallReply,
  ToWorker,
  WorkerCall,
} from '../protocol';
import type { Options } from '../options';
import type { PixelStory } from '../pixel-story';
import { StageWatch } from '../stage-watch';
import type { GivenModules } from '../student-code';

// A reply's value is the request's own type; the call that made it (request<T>) gives it back as that.
type Pending = { resolve: (v: unknown) => void; reject: (e: Error) => void; method: string; sent: number };

const LOADS = ['load', 'loadBytes', 'loadMesh', 'loadScene'];

export class Renderer {
  /** Bumped by every call that changes what a frame shows; frames carry the
   * version they were rendered at, so a caller can wait for its change to show. */
  version = 0;
  info: InitInfo | null = null;
  onFrame: (frame: FrameMessage) => void = () => {};
  onError: (message: string) => void = (message) => console.error(message);
  /** A student stage failed in the render thread (student-host.ts listens). */
  onStageError: (message: StageErrorMessage) => void = () => {};

  // What the watchdog reads (watchdog.ts): when the last frame arrived, and how
  // many frames the main thread holds (with two, the render thread cannot render).
  lastFrameAt = 0;
  lastFrameVersion = -1;
  lastFrameStudent = 0;
  held = 0;
  /** The render thread's note of which stage runs student code (null: not shared). */
  watch = new StageWatch(null);
  /** Restarts so far. */
  restarts = 0;

  private workerNow: Worker;
  private continuousNow = true;
  private nextId = 1;
  private pending = new Map<number, Pending>();
  private readonly restartListeners: Array<() => void> = [];
  // A frame goes back every frame: one message and one transfer list, refilled.
  private readonly releaseMessage: ReleaseMessage = { type: 'release', target: 0, pixels: null };
  private readonly releaseTransfer: Transferable[] = [];

  // What a restarted render thread needs to show the same picture: the options as
  // sent so far (each key as last set), the model last loaded, and where to load from.
  private readonly options: Options = {};
  private model: ModelSource | null = null;
  private contract = true;
  private bases: { wasmBase: string; pageBase: string; shared: boolean } | null = null;

  // The standby render thread (prepareStandby), and the timer that retires it.
  private standby: { worker: Worker; watch: StageWatch; model: ModelSource | null } | null = null;
  private standbyTimer: ReturnType<typeof setTimeout> | undefined;

  constructor() {
    this.workerNow = this.spawn();
    this.listen(this.workerNow);
  }

  get worker(): Worker {
    return this.workerNow;
  }

  get continuous(): boolean {
    return this.continuousNow;
  }

  /** Loads the WebAssembly module in the worker: the shared-memory build when the
   * page is cross-origin isolated, the plain one otherwise. */
  async init(wasmBase: string, pageBase: string, shared: boolean): Promise<InitInfo> {
    this.bases = { wasmBase, pageBase, shared };
    this.info = await this.start(null);
    return this.info;
  }

  load(name: string, tessellation?: number): Promise<LoadResult> {
    return this.remember(this.call({ method: 'load', args: [name, tessellation] }, true), {
      kind: 'load',
      name,
      tessellation,
    });
  }

  loadBytes(bytes: Uint8Array, label: string): Promise<LoadResult> {
    // The bytes go to the worker by transfer; a copy stays here for a restart.
    const kept = bytes.slice();
    return this.remember(
      this.call({ method: 'loadBytes', args: [bytes, label] }, true, [bytes.buffer as ArrayBuffer]),
      {
        kind: 'loadBytes',
        bytes: kept,
        label,
      },
    );
  }

  loadMesh(mesh: MeshInput): Promise<LoadResult> {
    // Copies, so the caller keeps its arrays (a transfer would detach them).
    return this.remember(this.call({ method: 'loadMesh', args: [mesh] }, true), { kind: 'loadMesh', mesh });
  }

  /** A lab's scene: from the next frame on, its objects move as it says (lab-scene.ts). */
  loadScene(scene: LabScene): Promise<LoadResult> {
    return this.remember(this.call({ method: 'loadScene', args: [scene] }, true), { kind: 'loadScene', scene });
  }

  set(options: Options): Promise<void> {
    // Kept for a restart as sent: the new thread applies each one on its own, so
    // one it refuses does not keep the others from it.
    for (const [key, value] of Object.entries(options))
      if (value !== undefined) (this.options as Record<string, unknown>)[key] = value;
    return this.call<void>({ method: 'set', args: [options] }, true);
  }

  overdraw(): Promise<OverdrawResult> {
    return this.call({ method: 'overdraw', args: [] }, false);
  }

  // ---- student stages (the StageHost, student-host.ts, is the way in) ----------

  setCode(stage: StageName, source: string, helpers: string, given: GivenModules): Promise<SetCodeReply> {
    return this.call({ method: 'setCode', args: [stage, source, helpers, given] }, true);
  }

  useReference(stage: StageName): Promise<void> {
    return this.call({ method: 'useReference', args: [stage] }, true);
  }

  setContract(on: boolean): Promise<void> {
    this.contract = on;
    return this.call({ method: 'setContract', args: [on] }, false);
  }

  compare(): Promise<CompareReply> {
    return this.call({ method: 'compare', args: [] }, false);
  }

  /** Calls `name`, a function the student's module for `stage` exports (null: no such function running). */
  studentCall(stage: StageName, name: string, input: unknown[]): Promise<StudentCallReply> {
    return this.call({ method: 'studentCall', args: [stage, name, input] }, false);
  }

  error(): Promise<ErrorFigures | null> {
    return this.call({ method: 'error', args: [] }, false);
  }
  /** The story of pixel (x, y) of the frame shown (pixel-story.ts). */
  inspect(x: number, y: number): Promise<PixelStory> {
    return this.call({ method: 'inspect', args: [x, y] }, false);
  }

  /** Requests sent and not answered yet: their method and when they were sent. */
  *pendingCalls(): Iterable<{ method: string; sent: number }> {
    yield* this.pending.values();
  }

  /** A load is on its way: the render thread may be busy with it for a while. */
  loading(): boolean {
    for (const p of this.pending.values()) if (LOADS.includes(p.method)) return true;
    return false;
  }

  /**
   * Stops the render thread and starts a new one with the same model, options,
   * camera and texture, every stage on the reference. Calls still waiting for an
   * answer fail (options still on their way are in the state taken over). Resolves
   * once the new thread has the state (its frames follow).
   *
   * The new thread is the standby when there is one (prepareStandby): it has the
   * model loaded already and only starts rendering, so the picture is back about a
   * frame later. Otherwise a new thread loads it all, which takes a few hundred ms.
   */
  async restart(): Promise<void> {
    const old = this.workerNow;
    old.onmessage = null;
    old.onerror = null;
    old.terminate();
    this.restarts++;
    const message = 'the render thread was restarted';
    for (const p of this.pending.values()) {
      if (p.method === 'set') p.resolve(undefined);
      else p.reject(new Error(message));
    }
    this.pending.clear();
    this.held = 0;
    this.lastFrameAt = performance.now();
    for (const listener of this.restartListeners) listener();
    const standby = this.standby;
    this.standby = null;
    if (standby) {
      this.workerNow = standby.worker;
      this.listen(standby.worker);
      this.watch = standby.watch;
      this.post({ type: 'start', restore: this.restoreState() });
      return;
    }
    this.workerNow = this.spawn();
    this.listen(this.workerNow);
    await this.start(this.restoreState());
  }

  /**
   * Keeps a second render thread ready to take over (while student code runs): the
   * module loaded, the model and options taken over, not rendering. Made again
   * when the model changes. Its answers are not listened to until it takes over.
   */
  prepareStandby(): void {
    clearTimeout(this.standbyTimer);
    if (!this.bases || (this.standby && this.standby.model === this.model)) return;
    this.standby?.worker.terminate();
    const worker = this.spawn();
    const buffer = StageWatch.buffer();
    const standby = { worker, watch: new StageWatch(buffer), model: this.model };
    worker.onerror = () => {
      worker.terminate();
      if (this.standby === standby) this.standby = null; // a restart makes a new thread instead
    };
    this.standby = standby;
    worker.postMessage({
      type: 'init',
      id: 0,
      ...this.bases,
      watch: buffer,
      restore: this.restoreState(),
      hold: true,
    } satisfies ToWorker);
  }

  /** No standby needed any more (after `afterMs`, so that Stop and Run again keep it). */
  dropStandby(afterMs = 0): void {
    clearTimeout(this.standbyTimer);
    this.standbyTimer = setTimeout(() => {
      this.standby?.worker.terminate();
      this.standby = null;
    }, afterMs);
  }

  private restoreState(): RestoreState {
    return {
      version: this.version,
      options: { ...this.options },
      model: this.model,
      continuous: this.continuousNow,
      contract: this.contract,
    };
  }

  /** Calls `listener` when the render thread is replaced, before the new one starts. */
  onRestart(listener: () => void): void {
    this.restartListeners.push(listener);
  }

  /** Gives a presented frame's buffer back to the render thread. Transfer path: the
   * pixels go with it, and the frame no longer has them. */
  release(frame: FrameMessage): void {
    this.held--;
    const m = this.releaseMessage;
    m.target = frame.target;
    m.pixels = frame.pixels;
    if (frame.pixels) {
      this.releaseTransfer[0] = frame.pixels.buffer;
      this.workerNow.postMessage(m, this.releaseTransfer);
      frame.pixels = null;
    } else {
      this.workerNow.postMessage(m);
    }
    m.pixels = null;
  }

  /** Continuous: render frame after frame (the frame rate is live). Otherwise the
   * worker renders only when something changed. */
  run(continuous: boolean): void {
    this.continuousNow = continuous;
    this.post({ type: 'run', continuous });
  }

  private spawn(): Worker {
    return new Worker(new URL('../worker/worker.ts', import.meta.url), { type: 'module', name: 'render' });
  }

  private listen(worker: Worker): void {
    worker.onmessage = (event: MessageEvent<FromWorker>) => this.receive(event.data);
    worker.onerror = (event) => {
      const message = `render thread: ${event.message || 'failed to start'}`;
      for (const p of this.pending.values()) p.reject(new Error(message));
      this.pending.clear();
      this.onError(message);
    };
  }

  private start(restore: RestoreState | null): Promise<InitInfo> {
    const id = this.nextId++;
    const done = this.expect<InitInfo>(id, 'init');
    const watch = StageWatch.buffer();
    this.watch = new StageWatch(watch);
    this.post({ type: 'init', id, ...this.bases!, watch, restore });
    return done;
  }

  private remember(loading: Promise<LoadResult>, model: ModelSource): Promise<LoadResult> {
    loading.then(
      () => {
        this.model = model;
        if (this.standby) this.prepareStandby(); // the standby must have this model too
      },
      () => {},
    );
    return loading;
  }

  private call<T>(call: WorkerCall, changes: boolean, transfer: Transferable[] = []): Promise<T> {
    const id = this.nextId++;
    if (changes) this.version++;
    const done = this.expect<T>(id, call.method);
    this.workerNow.postMessage({ type: 'call', id, version: this.version, ...call }, transfer);
    return done;
  }

  private expect<T>(id: number, method: string): Promise<T> {
    return new Promise<T>((resolve, reject) =>
      this.pending.set(id, { resolve: (v) => resolve(v as T), reject, method, sent: performance.now() }),
    );
  }

  private post(message: ToWorker): void {
    this.workerNow.postMessage(message);
  }

  private receive(message: FromWorker): void {
    switch (message.type) {
      case 'frame':
        this.held++;
        this.lastFrameAt = performance.now();
        this.lastFrameVersion = message.version;
        this.lastFrameStudent = message.student;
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
      case 'stage-error':
        this.onStageError(message);
        break;
      case 'error':
        this.onError(message.message);
        break;
    }
  }
}
