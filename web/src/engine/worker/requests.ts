// The render thread's requests: what the main thread asks of the pipeline (load a
// model, a mesh or a file; set options; read the overdraw counts), each answered
// by one reply. Frames are the render loop's (render-loop.ts); this side changes
// the scene they show, and tells the loop what changed and when.
//
// Student stages arrive here too: setCode compiles a stage's source in this
// thread (never on the page's) and puts it in its slot; the loop runs it.
import { EaselCore, SHAPES, STAGES, type MeshInput, type StageName } from '../core';
import { SHAPE_TESSELLATION, decodeImage, fetchBytes, fetchModelIndex, isShape, type ModelEntry } from '../models';
import { SceneClock, buildScene, poseScene, type LabScene } from '../lab-scene';
import { StageWatch } from '../stage-watch';
import { messageOf, type RenderLoop, type WorkerScope } from './render-loop';
import type { InitInfo, LoadResult, RestoreState, SetCodeReply, StudentCallReply, ToWorker } from '../protocol';
import { checkOptions, type Options } from '../options';
import { givenProblem, type GivenModules } from '../student-code';
import { tellPixel } from './inspect-frame';

// Canvas 2D paints one colour per triangle, so per-pixel modes (Phong, texture,
// bump) are lit per vertex for it, as Gouraud, and averaged over each triangle.
const PER_PIXEL = ['phong', 'textured', 'bump'];
function coreShading(shading: string, raster: string): string {
  return raster === 'canvas2d' && PER_PIXEL.includes(shading) ? 'gouraud' : shading;
}

export class Requests {
  private core: EaselCore | null = null;
  private readonly loop: RenderLoop;
  private readonly scope: WorkerScope;
  private pageBase = '';
  private fileModels: ModelEntry[] = [];
  private loadChain: Promise<unknown> = Promise.resolve(); // loads apply in call order
  private path: InitInfo['path'] | null = null;
  private takeOver: RestoreState | null = null; // a standby told to start before it was ready

  // What this side must know of the options it passes on to the core.
  private zbuffer = true;
  private modelTexture = false; // the loaded model brought its own texture
  private madeTexture = ''; // the procedural texture set for models without one

  constructor(loop: RenderLoop, scope: WorkerScope) {
    this.loop = loop;
    this.scope = scope;
  }

  handle(message: ToWorker): void {
    switch (message.type) {
      case 'init':
        this.loop.slots.watch = new StageWatch(message.watch);
        this.init(message.wasmBase, message.pageBase, message.shared, message.restore).then(
          (info) => {
            this.reply(message.id, info);
            this.path = info.path;
            if (!message.hold) this.loop.start(this.core!, info.path);
            else if (this.takeOver) this.start(this.takeOver);
          },
          (error) => this.replyError(message.id, error),
        );
        return;
      case 'start':
        // A standby taking over: from now on this thread renders.
        if (this.core && this.path) this.start(message.restore);
        else this.takeOver = message.restore;
        return;
      case 'release':
        this.loop.release(message.target, message.pixels);
        return;
      case 'run':
        this.loop.run(message.continuous);
        return;
      case 'call':
        break;
    }
    if (!this.core) {
      this.replyError(message.id, 'the pipeline is not loaded yet');
      return;
    }
    const { id, version } = message;
    if (message.method === 'overdraw') {
      this.overdraw(id, version);
      return;
    }
    if (message.method === 'compare') {
      this.loop.compare().then(
        (reply) => this.reply(id, reply, [reply.student.buffer, reply.reference.buffer]),
        (error) => this.replyError(id, error),
      );
      return;
    }
    if (message.method === 'error') {
      this.loop.error().then(
        (figures) => this.reply(id, figures),
        (error) => this.replyError(id, error),
      );
      return;
    }
    if (message.method === 'inspect') {
      this.inspect(id, ...message.args);
      return;
    }
    if (message.method === 'studentCall') {
      this.studentCall(id, ...message.args);
      return;
    }
    if (message.method === 'setContract') {
      this.loop.slots.contract = message.args[0] === true;
      this.reply(id, undefined);
      return;
    }
    this.loop.received(version);
    if (message.method === 'useReference') {
      const stage = stageIndex(message.args[0]);
      if (stage < 0)
        this.replyError(
          id,
          `useReference: ${JSON.stringify(message.args[0])} is not a stage; the stages are: ${STAGES.join(', ')}`,
        );
      else {
        this.loop.slots.clear(stage);
        this.reply(id, undefined);
      }
      this.loop.changed();
      return;
    }
    if (message.method === 'setCode') {
      this.setCode(id, version, ...message.args);
      return;
    }
    if (message.method === 'set') {
      try {
        this.set(this.loop.deferSize(message.args[0], version));
        this.reply(id, undefined);
      } catch (error) {
        this.replyError(id, error);
      }
      this.loop.changed();
      return;
    }
    // Loads may fetch, so they finish later; they apply one after another in the
    // order they were asked for, and until one is in, frames keep showing the
    // previous model (tagged with the version before the load).
    this.loop.begin(version);
    const run =
      message.method === 'load'
        ? (
            (name, tessellation) => () =>
              this.load(name, tessellation)
          )(message.args[0], message.args[1])
        : message.method === 'loadBytes'
          ? (
              (bytes, label) => async () =>
                this.loadBytes(bytes, label)
            )(message.args[0], message.args[1])
          : message.method === 'loadScene'
            ? (
                (scene) => async () =>
                  this.loadScene(scene)
              )(message.args[0])
            : (
                (mesh) => async () =>
                  this.loadMesh(mesh)
              )(message.args[0]);
    const done = this.loadChain.then(() => {
      this.loop.scene = null; // a lab's scene moves until another model comes in
      return run();
    });
    this.loadChain = done.catch(() => {});
    done
      .then(
        (result) => this.reply(id, result),
        (error) => this.replyError(id, error),
      )
      .finally(() => this.loop.finish(version));
  }

  private reply(id: number, value: unknown, transfer: Transferable[] = []): void {
    this.scope.postMessage({ type: 'reply', id, ok: true, value }, transfer);
  }

  private replyError(id: number, error: unknown): void {
    this.scope.postMessage({ type: 'reply', id, ok: false, error: messageOf(error) });
  }

  private async init(wasmBase: string, base: string, shared: boolean, restore: RestoreState | null): Promise<InitInfo> {
    this.pageBase = base;
    const [core, models] = await Promise.all([EaselCore.create(wasmBase, shared), fetchModelIndex(base)]);
    this.core = core;
    core.set({ threads: core.availableThreads }); // every core, until set() pins a count
    const path =
      shared && typeof SharedArrayBuffer !== 'undefined' && core.memory instanceof SharedArrayBuffer
        ? 'shared'
        : 'transfer';
    this.fileModels = models.filter((m) => !isShape(m.name));
    const variants: Record<string, string[]> = {};
    for (const stage of STAGES) variants[stage] = EaselCore.variants(stage);
    if (restore) {
      // A restart: the page knows the shapes already; what it needs is the picture back, fast.
      await this.restore(restore);
      return { ...this.about(path), variants, shapes: {} };
    }
    // Count each shape's triangles once, so the model picker can show them.
    const shapes: Record<string, number> = {};
    for (const name of SHAPES) {
      try {
        shapes[name] = core.loadShape(name, SHAPE_TESSELLATION[name] || undefined).triangles;
      } catch {
        shapes[name] = 0;
      }
    }
    return { ...this.about(path), variants, shapes };
  }

  private about(path: InitInfo['path']): Omit<InitInfo, 'variants' | 'shapes'> {
    const core = this.core!;
    return { path, width: core.width, height: core.height, models: this.fileModels, threads: core.availableThreads };
  }

  /** Takes over the state of a render thread that was stopped: options (camera,
   * texture settings and all), then the model, each stage on the reference. What
   * fails here is reported, and the rest still applies. */
  private async restore(state: RestoreState): Promise<void> {
    this.restoreOptions(state);
    const model = state.model;
    try {
      if (model?.kind === 'load') await this.load(model.name, model.tessellation);
      else if (model?.kind === 'loadBytes') this.loadBytes(model.bytes, model.label);
      else if (model?.kind === 'loadMesh') this.loadMesh(model.mesh);
      else if (model?.kind === 'loadScene') this.loadScene(model.scene);
    } catch (error) {
      this.scope.postMessage({ type: 'error', message: `restart: model not restored: ${messageOf(error)}` });
    }
  }

  private restoreOptions(state: RestoreState): void {
    // One option at a time (the size as one), so one refused keeps none of the others out.
    const { width, height, ...rest } = state.options;
    const each: Options[] = Object.entries(rest).map(([key, value]) => ({ [key]: value }));
    if (width !== undefined || height !== undefined) each.unshift({ width, height });
    for (const options of each) {
      try {
        this.set(options);
      } catch (error) {
        this.scope.postMessage({ type: 'error', message: `restart: option not restored: ${messageOf(error)}` });
      }
    }
    this.loop.slots.contract = state.contract;
    this.loop.received(state.version);
    this.loop.run(state.continuous);
  }

  /** A standby starts rendering, with the options as they are now. */
  private start(state: RestoreState): void {
    this.takeOver = null;
    this.restoreOptions(state);
    this.loop.start(this.core!, this.path!);
  }

  // ---- the pixel inspector ----------------------------------------------------

  private inspect(id: number, x: number, y: number): void {
    const core = this.core!;
    const { raster } = this.loop.look;
    try {
      if (raster !== 'halfspace')
        throw new Error(
          `inspect: the frame is drawn by the '${raster}' raster; the inspector tells the half-space raster's story`,
        );
      core.checkPixel(x, y);
    } catch (error) {
      this.replyError(id, error);
      return;
    }
    const start = performance.now();
    tellPixel(core, this.loop, x, y).then(
      (story) => this.reply(id, { ...story, ms: performance.now() - start }),
      (error) => this.replyError(id, error),
    );
  }

  // ---- student stages ---------------------------------------------------------

  // Compiling takes a moment (the modules load asynchronously); until the stage is
  // in its slot, frames are tagged with the version before, as during a load.
  private studentCall(id: number, stage: StageName, name: string, input: unknown[]): void {
    const i = stageIndex(stage);
    if (i < 0) {
      this.replyError(id, `studentCall: ${JSON.stringify(stage)} is not a stage; the stages are: ${STAGES.join(', ')}`);
      return;
    }
    try {
      this.reply(id, this.loop.slots.call(i, String(name), Array.isArray(input) ? input : []));
    } catch (error) {
      // The value would not clone (a function, say): as good as a throw.
      this.reply(id, {
        ok: false,
        error: { message: `${name}() returned what cannot leave the render thread: ${messageOf(error)}` },
      } satisfies StudentCallReply);
    }
  }

  private setCode(
    id: number,
    version: number,
    stage: StageName,
    source: unknown,
    helpers: unknown,
    given: unknown,
  ): void {
    const i = stageIndex(stage);
    const problem =
      i < 0
        ? `${JSON.stringify(stage)} is not a stage; the stages are: ${STAGES.join(', ')}`
        : typeof source !== 'string' || typeof helpers !== 'string'
          ? 'the source and the helpers must be strings'
          : givenProblem(given);
    if (problem !== null) {
      this.replyError(id, `setCode: ${problem}`);
      this.loop.changed();
      return;
    }
    this.loop.begin(version);
    this.loop.slots
      .load(i, source as string, helpers as string, given as GivenModules)
      .then(
        (result: SetCodeReply) => this.reply(id, result),
        (error) => this.reply(id, { ok: false, error: { message: messageOf(error) } } satisfies SetCodeReply),
      )
      .finally(() => this.loop.finish(version));
  }

  // ---- models -----------------------------------------------------------------

  private async load(name: string, tessellation?: number): Promise<LoadResult> {
    const core = this.core!;
    if (isShape(name)) {
      const result = core.loadShape(name, tessellation ?? (SHAPE_TESSELLATION[name] || undefined));
      this.modelTexture = false;
      this.refreshTexture();
      return this.withBounds(result);
    }
    const entry = this.fileModels.find((m) => m.name === name);
    if (!entry) {
      const names = [...SHAPES, ...this.fileModels.map((m) => m.name)];
      throw new Error(`unknown model '${name}'; the models are: ${names.join(', ')}`);
    }
    const url = new URL(entry.url, this.pageBase);
    // Fetch and decode everything first, so a failure leaves the scene as it was.
    const [bytes, texture] = await Promise.all([
      fetchBytes(url),
      entry.texture ? decodeImage(new URL(entry.texture, this.pageBase)) : Promise.resolve(null),
    ]);
    const result = withContext(name, () => core.loadModel(bytes));
    if (texture) {
      core.setTexture(texture.rgba, texture.width, texture.height);
      this.modelTexture = true;
      this.madeTexture = '';
    } else {
      this.modelTexture = false;
      this.refreshTexture();
    }
    return this.withBounds(result);
  }

  private loadBytes(bytes: Uint8Array, label: string): LoadResult {
    const result = withContext(label, () => this.core!.loadModel(bytes));
    this.modelTexture = false;
    this.refreshTexture();
    return this.withBounds(result);
  }

  private loadScene(scene: LabScene): LoadResult {
    const core = this.core!;
    const result = withContext('loadScene', () => buildScene(core, scene));
    poseScene(core, scene, 0);
    this.loop.scene = new SceneClock(scene);
    this.modelTexture = false;
    this.refreshTexture();
    return this.withBounds(result);
  }

  private loadMesh(mesh: MeshInput): LoadResult {
    const result = withContext('loadMesh', () => this.core!.loadMesh(mesh));
    this.modelTexture = false;
    this.refreshTexture();
    return this.withBounds(result);
  }

  /** The load's counts and warnings, and the scene's bounds for fitting the camera. */
  private withBounds(result: { vertices: number; triangles: number; warnings?: string[] }): LoadResult {
    const b = this.core!.bounds();
    return { warnings: [], ...result, bounds: { min: b.slice(0, 3), max: b.slice(3, 6) } };
  }

  // Models without a texture of their own get a procedural one: a checker board to
  // show texture coordinates, bricks (whose height map has crisp mortar) for bump.
  private refreshTexture(): void {
    if (this.modelTexture) return;
    const wanted = this.loop.look.shading === 'bump' ? 'bricks' : 'checker';
    if (wanted === this.madeTexture) return;
    this.core!.makeTexture(wanted);
    this.madeTexture = wanted;
  }

  // ---- options ----------------------------------------------------------------

  private set(options: Options): void {
    const look = this.loop.look;
    checkOptions(options);
    const { depth, ...next }: Options = { ...options };
    if (depth !== undefined) look.depth = depth; // the render loop applies it frame by frame
    const raster = options.raster ?? look.raster;
    const zbuffer = options.zbuffer ?? this.zbuffer;
    const shading = options.shading ?? look.shading;
    // Canvas 2D has no depth test: it relies on the view stage's back-to-front sort,
    // which the core does when the z-buffer is off.
    if (raster === 'canvas2d') next.zbuffer = false;
    else if (look.raster === 'canvas2d' || options.zbuffer !== undefined) next.zbuffer = zbuffer;
    const effective = coreShading(shading, raster);
    if (options.shading !== undefined || effective !== coreShading(look.shading, look.raster))
      next.shading = effective as Options['shading'];
    this.core!.set(next);
    look.raster = raster;
    this.zbuffer = zbuffer;
    const frame = this.loop.frameLook;
    if (next.shading !== undefined) frame.shading = next.shading;
    if (next.zbuffer !== undefined) frame.zbuffer = next.zbuffer;
    if (next.cull !== undefined) frame.cull = next.cull;
    if (options.background) {
      const [r, g, b] = options.background;
      look.background = (0xff000000 | (b << 16) | (g << 8) | r) >>> 0;
    }
    if (options.shading) {
      look.shading = options.shading;
      this.refreshTexture();
    }
  }

  private overdraw(id: number, version: number): void {
    this.loop.whenRendered(version, (failure) => {
      try {
        if (failure) throw new Error(failure);
        const result = this.core!.overdraw(); // a copy: ours to transfer
        this.reply(id, result, [result.counts.buffer]);
      } catch (error) {
        this.replyError(id, error);
      }
    });
  }
}

function stageIndex(stage: unknown): number {
  return typeof stage === 'string' ? (STAGES as readonly string[]).indexOf(stage) : -1;
}

function withContext<T>(label: string, fn: () => T): T {
  try {
    return fn();
  } catch (error) {
    const message = messageOf(error);
    throw new Error(message.startsWith(`${label}:`) ? message : `${label}: ${message}`);
  }
}
