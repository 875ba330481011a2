// The render thread (DESIGN.md, Threads). It owns the WebAssembly pipeline, runs
// the stages of each frame in order, and hands finished frames to the main thread,
// which draws each one once and gives its buffer back.
//
// Two ways to hand a frame over:
// - shared: the module's memory is a SharedArrayBuffer the main thread can read.
//   Frames alternate between colour buffers 0 and 1 (double buffering); the main
//   thread copies the finished one out and releases it.
// - transfer: plain memory. The finished frame is copied into one of two
//   ArrayBuffers that travel to the main thread and back by transfer.
// Either way a buffer the main thread holds is never rendered into.
import { EaselCore } from './core';
import { Canvas2DRaster } from './canvas2d-raster';
import { SHAPES, SHAPE_NAMES, decodeImage, fetchBytes, fetchModelIndex, type ModelEntry } from './models';
import {
  STAGES,
  type FramePath,
  type FrameMessage,
  type InitInfo,
  type LoadResult,
  type MeshInput,
  type SetOptions,
  type StageName,
  type ToWorker,
} from './renderer';

interface WorkerScope {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  onmessage: ((event: MessageEvent<ToWorker>) => void) | null;
}
const scope = self as unknown as WorkerScope;

let core: EaselCore | null = null;
let path: FramePath = 'transfer';
let pageBase = '';
let fileModels: ModelEntry[] = [];

// What the worker needs to know about the options it passes on to the core.
let shading = 'gouraud';
let raster = 'halfspace';
let zbuffer = true;
let background = 0xff2a2420; // RGBA8 as stored, R in the low byte: the core's default
let modelTexture = false; // the loaded model brought its own texture
let madeTexture = ''; // the procedural texture set for models without one

// Frame pacing.
let continuous = true;
let latestVersion = 0; // the last state version received
const loadsInProgress: number[] = []; // versions of loads not finished, in order
let loadChain: Promise<unknown> = Promise.resolve(); // loads apply in call order
let renderedVersion = -1; // the version the last frame showed
let renderedFrames = 0;
let failed = -1; // the version at which rendering threw; retried on the next change

const held: [boolean, boolean] = [false, false]; // shared: colour buffer held by main
let nextTarget: 0 | 1 = 0;
const pool: ArrayBuffer[] = []; // transfer: free frame buffers
let inFlight = 0; // transfer: frames posted and not yet released
let sentMemory: ArrayBufferLike | null = null;

const canvas2d = new Canvas2DRaster();

// Each stage of a frame is one call on the whole frame (house rule 3). The raster
// slot runs the Canvas 2D variant when it is selected.
const stageRunners: Record<StageName, (target: 0 | 1) => void> = {
  object: () => core!.runStage('object'),
  world: () => core!.runStage('world'),
  view: () => core!.runStage('view'),
  screen: () => core!.runStage('screen'),
  raster: (target) => {
    if (raster === 'canvas2d') canvas2d.draw(core!, target, shading, background);
    else core!.runStage('raster');
  },
};

// One message object, refilled for every frame (postMessage copies it).
const frameMessage: FrameMessage = {
  type: 'frame',
  frame: 0,
  version: 0,
  width: 0,
  height: 0,
  target: 0,
  memory: null,
  offset: 0,
  buffer: null,
  ms: { object: 0, world: 0, view: 0, screen: 0, raster: 0 },
  frameMs: 0,
  stats: { trianglesIn: 0, trianglesDrawn: 0, pixelsWritten: 0, allocationsLastFrame: 0, heapBytes: 0, streams: [] },
};

/** Frames may be tagged with this version: every change up to it is applied. */
function appliedVersion(): number {
  return loadsInProgress.length ? loadsInProgress[0] - 1 : latestVersion;
}

function freeTarget(): 0 | 1 | null {
  if (path === 'transfer') return inFlight < 2 ? 0 : null;
  if (!held[nextTarget]) return nextTarget;
  const other = (1 - nextTarget) as 0 | 1;
  return held[other] ? null : other;
}

// ---- the render loop ----------------------------------------------------------
// Frames are started from a message-channel task rather than a timer: no clamping,
// and requests that arrive meanwhile are handled between frames.
const loop = new MessageChannel();
let scheduled = false;
loop.port1.onmessage = () => {
  scheduled = false;
  tick();
};

function schedule(): void {
  if (scheduled || !core) return;
  scheduled = true;
  loop.port2.postMessage(0);
}

function tick(): void {
  if (!core) return;
  if (pendingSize && !applySize()) return;
  const version = appliedVersion();
  if (failed === version) return;
  if (!continuous && renderedVersion === version) return;
  const target = freeTarget();
  if (target === null) return; // a release will schedule the next frame
  try {
    renderFrame(target, version);
  } catch (error) {
    failed = version;
    const message = `frame failed: ${messageOf(error)}`;
    post({ type: 'error', message });
    answerAfterFrame(message);
    return;
  }
  schedule();
}

function renderFrame(target: 0 | 1, version: number): void {
  const c = core!;
  const ms = frameMessage.ms;
  const start = performance.now();
  c.beginFrame(target);
  for (const stage of STAGES) {
    const t = performance.now();
    stageRunners[stage](target);
    ms[stage] = performance.now() - t;
  }
  c.endFrame();

  renderedFrames++;
  renderedVersion = version;
  frameMessage.frame = renderedFrames;
  frameMessage.version = version;
  frameMessage.width = c.width;
  frameMessage.height = c.height;
  frameMessage.target = target;
  frameMessage.stats = c.stats();

  const view = c.colorView(target);
  if (path === 'shared') {
    held[target] = true;
    nextTarget = (1 - target) as 0 | 1;
    const memory = c.memory;
    frameMessage.memory = memory !== sentMemory ? (memory as SharedArrayBuffer) : null;
    sentMemory = memory;
    frameMessage.offset = view.byteOffset;
    frameMessage.buffer = null;
    frameMessage.frameMs = performance.now() - start;
    scope.postMessage(frameMessage);
  } else {
    let buffer = pool.pop();
    if (!buffer || buffer.byteLength !== view.byteLength) buffer = new ArrayBuffer(view.byteLength);
    new Uint8Array(buffer).set(view);
    inFlight++;
    frameMessage.memory = null;
    frameMessage.offset = 0;
    frameMessage.buffer = buffer;
    frameMessage.frameMs = performance.now() - start;
    scope.postMessage(frameMessage, [buffer]);
  }
  frameMessage.buffer = null;
  frameMessage.stats = null!;
  answerAfterFrame();
}

// Requests that need a frame drawn with the state they were sent after.
// `run` gets an error message instead when rendering failed.
const afterFrame: Array<{ version: number; run: (error?: string) => void }> = [];
function whenRendered(version: number, run: (error?: string) => void): void {
  if (renderedVersion >= version) run();
  else {
    afterFrame.push({ version, run });
    schedule();
  }
}
function answerAfterFrame(error?: string): void {
  for (let i = 0; i < afterFrame.length; ) {
    if (error || afterFrame[i].version <= renderedVersion) afterFrame.splice(i, 1)[0].run(error);
    else i++;
  }
}

// ---- requests ---------------------------------------------------------------
function post(message: unknown, transfer: Transferable[] = []): void {
  scope.postMessage(message, transfer);
}

function reply(id: number, value: unknown, transfer: Transferable[] = []): void {
  post({ type: 'reply', id, ok: true, value }, transfer);
}

function replyError(id: number, error: unknown): void {
  post({ type: 'reply', id, ok: false, error: messageOf(error) });
}

function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

async function init(wasmBase: string, base: string, shared: boolean): Promise<InitInfo> {
  pageBase = base;
  const [created, models] = await Promise.all([EaselCore.create(wasmBase, shared), fetchModelIndex(base)]);
  core = created;
  path = shared && typeof SharedArrayBuffer !== 'undefined' && core.memory instanceof SharedArrayBuffer ? 'shared' : 'transfer';
  fileModels = models.filter((m) => !(m.name in SHAPES));
  // Count each shape's triangles once, so the model picker can show them.
  const shapes: Record<string, number> = {};
  for (const name of SHAPE_NAMES) {
    try {
      shapes[name] = core.loadShape(name, SHAPES[name] || undefined).triangles;
    } catch {
      shapes[name] = 0;
    }
  }
  const variants: Record<string, string[]> = {};
  for (const stage of STAGES) variants[stage] = EaselCore.variants(stage);
  if (!variants.raster.includes('canvas2d')) variants.raster.push('canvas2d');
  return { path, width: core.width, height: core.height, variants, shapes, models: fileModels };
}

function modelNames(): string[] {
  return [...SHAPE_NAMES, ...fileModels.map((m) => m.name)];
}

async function load(name: string): Promise<LoadResult> {
  const c = core!;
  if (name in SHAPES) {
    const result = c.loadShape(name, SHAPES[name] || undefined);
    modelTexture = false;
    refreshTexture();
    return withBounds(result);
  }
  const entry = fileModels.find((m) => m.name === name);
  if (!entry) throw new Error(`unknown model '${name}'; the models are: ${modelNames().join(', ')}`);
  const url = new URL(entry.url, pageBase);
  // Fetch and decode everything first, so a failure leaves the scene as it was.
  const [bytes, texture] = await Promise.all([
    fetchBytes(url),
    entry.texture ? decodeImage(new URL(entry.texture, pageBase)) : Promise.resolve(null),
  ]);
  const result = withContext(name, () => c.loadModel(bytes));
  if (texture) {
    c.setTexture(texture.rgba, texture.width, texture.height);
    modelTexture = true;
    madeTexture = '';
  } else {
    modelTexture = false;
    refreshTexture();
  }
  return withBounds(result);
}

function loadBytes(bytes: Uint8Array, label: string): LoadResult {
  const result = withContext(label, () => core!.loadModel(bytes));
  modelTexture = false;
  refreshTexture();
  return withBounds(result);
}

function loadMesh(mesh: MeshInput): LoadResult {
  const result = withContext('loadMesh', () => core!.loadMesh(mesh));
  modelTexture = false;
  refreshTexture();
  return withBounds(result);
}

/** The load's counts, and the scene's bounds for fitting the camera. */
function withBounds(result: { vertices: number; triangles: number }): LoadResult {
  const b = core!.bounds();
  return { ...result, bounds: { min: b.slice(0, 3), max: b.slice(3, 6) } };
}

function withContext<T>(label: string, fn: () => T): T {
  try {
    return fn();
  } catch (error) {
    const message = messageOf(error);
    throw new Error(message.startsWith(`${label}:`) ? message : `${label}: ${message}`);
  }
}

// Models without a texture of their own get a procedural one: a checker board to
// show texture coordinates, bricks (whose height map has crisp mortar) for bump.
function refreshTexture(): void {
  if (modelTexture) return;
  const wanted = shading === 'bump' ? 'bricks' : 'checker';
  if (wanted === madeTexture) return;
  core!.makeTexture(wanted as 'checker' | 'bricks');
  madeTexture = wanted;
}

// Canvas 2D paints one colour per triangle, so per-pixel modes (Phong, texture,
// bump) are lit per vertex for it, as Gouraud, and averaged over each triangle.
const PER_PIXEL = ['phong', 'textured', 'bump'];
function coreShading(shadingName: string, rasterName: string): string {
  return rasterName === 'canvas2d' && PER_PIXEL.includes(shadingName) ? 'gouraud' : shadingName;
}

// Shared path: a new size reallocates the colour buffers, so it waits until the
// main thread holds neither of them (no frames are rendered meanwhile).
let pendingSize: { width?: number; height?: number; version: number } | null = null;

function deferSize(options: SetOptions, version: number): SetOptions {
  if (path !== 'shared' || (options.width === undefined && options.height === undefined)) return options;
  if (!pendingSize && !held[0] && !held[1]) return options;
  const { width, height, ...rest } = options;
  if (!pendingSize) {
    pendingSize = { version };
    loadsInProgress.push(version);
    loadsInProgress.sort((a, b) => a - b);
  }
  if (width !== undefined) pendingSize.width = width;
  if (height !== undefined) pendingSize.height = height;
  return rest;
}

/** Applies a deferred size once both buffers are free; false while it waits. */
function applySize(): boolean {
  if (held[0] || held[1]) return false;
  const { width, height, version } = pendingSize!;
  pendingSize = null;
  loadsInProgress.splice(loadsInProgress.indexOf(version), 1);
  try {
    core!.set({ width, height });
  } catch (error) {
    post({ type: 'error', message: `size not applied: ${messageOf(error)}` });
  }
  return true;
}

function set(options: SetOptions): void {
  const next: SetOptions = { ...options };
  const nextRaster = options.raster ?? raster;
  const nextZbuffer = options.zbuffer ?? zbuffer;
  const nextShading = options.shading ?? shading;
  // Canvas 2D has no depth test: it relies on the view stage's back-to-front sort,
  // which the core does when the z-buffer is off.
  if (nextRaster === 'canvas2d') next.zbuffer = false;
  else if (raster === 'canvas2d' || options.zbuffer !== undefined) next.zbuffer = nextZbuffer;
  const effective = coreShading(nextShading, nextRaster);
  if (options.shading !== undefined || effective !== coreShading(shading, raster)) next.shading = effective as SetOptions['shading'];
  core!.set(next);
  raster = nextRaster;
  zbuffer = nextZbuffer;
  if (options.background) {
    const [r, g, b] = options.background;
    background = (0xff000000 | (b << 16) | (g << 8) | r) >>> 0;
  }
  if (options.shading) {
    shading = options.shading;
    refreshTexture();
  }
}

function overdraw(id: number, version: number): void {
  whenRendered(version, (failure) => {
    try {
      if (failure) throw new Error(failure);
      const result = core!.overdraw(); // a copy: ours to transfer
      reply(id, result, [result.counts.buffer]);
    } catch (error) {
      replyError(id, error);
    }
  });
}

scope.onmessage = (event) => {
  const message = event.data;
  switch (message.type) {
    case 'init':
      init(message.wasmBase, message.pageBase, message.shared).then(
        (info) => {
          reply(message.id, info);
          schedule();
        },
        (error) => replyError(message.id, error),
      );
      return;
    case 'release':
      if (path === 'shared') held[message.target] = false;
      else {
        inFlight--;
        if (message.buffer && pool.length < 2) pool.push(message.buffer);
      }
      schedule();
      return;
    case 'run':
      continuous = message.continuous;
      schedule();
      return;
    case 'call':
      break;
  }
  if (!core) {
    replyError(message.id, 'the pipeline is not loaded yet');
    return;
  }
  const { id, version } = message;
  if (message.method === 'overdraw') {
    overdraw(id, version);
    return;
  }
  latestVersion = Math.max(latestVersion, version);
  if (message.method === 'set') {
    try {
      set(deferSize(message.args[0], version));
      reply(id, undefined);
    } catch (error) {
      replyError(id, error);
    }
    failed = -1;
    schedule();
    return;
  }
  // Loads may fetch, so they finish later; they apply one after another in the
  // order they were asked for, and until one is in, frames keep showing the
  // previous model (tagged with the version before the load).
  loadsInProgress.push(version);
  const run =
    message.method === 'load'
      ? ((name) => () => load(name))(message.args[0])
      : message.method === 'loadBytes'
        ? ((bytes, label) => async () => loadBytes(bytes, label))(message.args[0], message.args[1])
        : ((mesh) => async () => loadMesh(mesh))(message.args[0]);
  const done = loadChain.then(run);
  loadChain = done.catch(() => {});
  done
    .then(
      (result) => reply(id, result),
      (error) => replyError(id, error),
    )
    .finally(() => {
      loadsInProgress.splice(loadsInProgress.indexOf(version), 1);
      failed = -1;
      schedule();
    });
};
