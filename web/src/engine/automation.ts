// window.easel: the one interface that tests, benchmarks, graders and outside tools
// drive (DESIGN.md, The automation surface). It is a boundary, so it checks what it
// is given and says clearly what was wrong; the pipeline behind it trusts it.
import type { Demo } from '../ui/demo';
import { SHAPE_NAMES } from './models';
import {
  DEBUG_VIEWS,
  SHADINGS,
  STAGES,
  type FramePath,
  type FrameStats,
  type InitInfo,
  type LoadResult,
  type MeshInput,
  type OverdrawResult,
  type SetOptions,
} from './renderer';

export interface BenchResult {
  medianMs: number;
  p95Ms: number;
  fps: number;
  stages: Record<string, number>;
  frames: number;
  /** The render thread's own time per frame (median), without waiting or presenting. */
  renderMs: number;
}

export interface EaselStats extends FrameStats {
  presentedFrames: number;
  renderedFrames: number;
  path: FramePath;
}

export interface Easel {
  ready: Promise<void>;
  models(): string[];
  load(name: string): Promise<LoadResult>;
  loadMesh(mesh: MeshInput): Promise<LoadResult>;
  set(options: SetOptions): void;
  variants(stage: string): string[];
  bench(frames: number): Promise<BenchResult>;
  pixels(): Promise<{ width: number; height: number; rgba: Uint8ClampedArray }>;
  overdraw(): Promise<OverdrawResult>;
  stats(): EaselStats;
  /** Resolves once a frame showing every change made so far is on the canvas. */
  frame(): Promise<void>;
}

declare global {
  interface Window {
    easel: Easel;
  }
}

const PRESENT_TIMEOUT_MS = 30_000;
const EMPTY_STATS: FrameStats = {
  trianglesIn: 0,
  trianglesDrawn: 0,
  pixelsWritten: 0,
  allocationsLastFrame: 0,
  heapBytes: 0,
  streams: [],
};

/** Installs window.easel at once; its calls wait for `started` to settle. */
export function installAutomation(started: Promise<{ demo: Demo; info: InitInfo }>): Easel {
  let demo: Demo | null = null;
  let info: InitInfo | null = null;
  const ready = started.then((s) => {
    demo = s.demo;
    info = s.info;
  });
  ready.catch(() => {});

  const need = (): { demo: Demo; info: InitInfo } => {
    if (!demo || !info) throw new Error('easel is not ready yet: await window.easel.ready first');
    return { demo, info };
  };
  const models = (): string[] => (info ? [...SHAPE_NAMES, ...info.models.map((m) => m.name)] : [...SHAPE_NAMES]);

  const framePresented = async (): Promise<void> => {
    const { demo } = need();
    let timer = 0;
    const timeout = new Promise<never>((_, reject) => {
      timer = window.setTimeout(
        () => reject(new Error(`no frame was presented within ${PRESENT_TIMEOUT_MS / 1000} s (is the page hidden, or did rendering fail?)`)),
        PRESENT_TIMEOUT_MS,
      );
    });
    try {
      await Promise.race([demo.presenter.whenPresented(demo.renderer.version), timeout]);
    } finally {
      clearTimeout(timer);
    }
  };

  const easel: Easel = {
    ready,

    models,

    async load(name) {
      await ready;
      if (typeof name !== 'string' || !models().includes(name)) {
        throw new Error(`load: unknown model ${JSON.stringify(name)}; the models are: ${models().join(', ')}`);
      }
      return need().demo.load(name);
    },

    async loadMesh(mesh) {
      await ready;
      return need().demo.loadMesh(checkMesh(mesh));
    },

    set(options) {
      const { demo, info } = need();
      checkOptions(options, info.variants.raster ?? []);
      void demo.set(options).catch(() => {});
    },

    variants(stage) {
      const { info } = need();
      if (!(STAGES as readonly string[]).includes(stage)) {
        throw new Error(`variants: unknown stage ${JSON.stringify(stage)}; the stages are: ${STAGES.join(', ')}`);
      }
      return [...(info.variants[stage] ?? [])];
    },

    async bench(frames) {
      await ready;
      if (!Number.isInteger(frames) || frames < 1 || frames > 100_000) {
        throw new Error(`bench: frames must be a whole number from 1 to 100000, not ${JSON.stringify(frames)}`);
      }
      return bench(need().demo, frames);
    },

    async pixels() {
      await ready;
      await framePresented();
      const { presenter } = need().demo;
      const { width, height } = presenter.canvas;
      const image = presenter.context.getImageData(0, 0, width, height);
      return { width, height, rgba: image.data };
    },

    async overdraw() {
      await ready;
      return need().demo.renderer.overdraw();
    },

    stats() {
      const presenter = demo?.presenter;
      return {
        ...(presenter?.last?.stats ?? EMPTY_STATS),
        presentedFrames: presenter?.presentedFrames ?? 0,
        renderedFrames: presenter?.renderedFrames ?? 0,
        path: presenter?.path ?? 'transfer',
      };
    },

    async frame() {
      await ready;
      await framePresented();
    },
  };
  window.easel = easel;
  return easel;
}

// ---- checks at the boundary ---------------------------------------------------

const OPTION_KEYS = ['width', 'height', 'shading', 'raster', 'zbuffer', 'cull', 'camera', 'debug', 'background', 'texture'];
const CAMERA_KEYS = ['eye', 'target', 'up', 'fovY', 'near', 'far', 'projection', 'orthoHeight'];

function fail(message: string): never {
  throw new Error(`set: ${message}`);
}

function oneOf(name: string, value: unknown, allowed: readonly string[]): void {
  if (typeof value !== 'string' || !allowed.includes(value)) {
    fail(`${name} must be one of ${allowed.join(', ')}; got ${JSON.stringify(value)}`);
  }
}

function vec3(name: string, value: unknown): void {
  if (!Array.isArray(value) || value.length !== 3 || !value.every((v) => typeof v === 'number' && Number.isFinite(v))) {
    fail(`camera.${name} must be an array of 3 finite numbers; got ${JSON.stringify(value)}`);
  }
}

export function checkOptions(options: SetOptions, rasters: string[]): void {
  if (!options || typeof options !== 'object') fail('options must be an object');
  for (const key of Object.keys(options)) {
    if (!OPTION_KEYS.includes(key)) fail(`unknown option '${key}'; the options are: ${OPTION_KEYS.join(', ')}`);
  }
  for (const key of ['width', 'height'] as const) {
    const v = options[key];
    if (v !== undefined && (!Number.isInteger(v) || v < 1 || v > 4096)) fail(`${key} must be a whole number from 1 to 4096; got ${JSON.stringify(v)}`);
  }
  if (options.shading !== undefined) oneOf('shading', options.shading, SHADINGS);
  if (options.raster !== undefined) oneOf('raster', options.raster, rasters);
  if (options.debug !== undefined) oneOf('debug', options.debug, DEBUG_VIEWS);
  for (const key of ['zbuffer', 'cull'] as const) {
    if (options[key] !== undefined && typeof options[key] !== 'boolean') fail(`${key} must be true or false; got ${JSON.stringify(options[key])}`);
  }
  const bg = options.background;
  if (bg !== undefined && !(Array.isArray(bg) && bg.length === 3 && bg.every((c) => Number.isInteger(c) && c >= 0 && c <= 255))) {
    fail(`background must be [r, g, b], whole numbers from 0 to 255; got ${JSON.stringify(bg)}`);
  }
  const texture = options.texture;
  if (texture !== undefined) {
    if (!texture || typeof texture !== 'object') fail("texture must be an object: { filter?: 'nearest' | 'bilinear', wrap?: 'repeat' | 'clamp' }");
    for (const key of Object.keys(texture)) if (key !== 'filter' && key !== 'wrap') fail(`unknown texture option '${key}'; the texture options are: filter, wrap`);
    if (texture.filter !== undefined) oneOf('texture.filter', texture.filter, ['nearest', 'bilinear']);
    if (texture.wrap !== undefined) oneOf('texture.wrap', texture.wrap, ['repeat', 'clamp']);
  }
  const camera = options.camera;
  if (camera !== undefined) {
    if (!camera || typeof camera !== 'object') fail('camera must be an object with eye and target');
    for (const key of Object.keys(camera)) {
      if (!CAMERA_KEYS.includes(key)) fail(`unknown camera option '${key}'; the camera options are: ${CAMERA_KEYS.join(', ')}`);
    }
    vec3('eye', camera.eye);
    vec3('target', camera.target);
    if (camera.up !== undefined) vec3('up', camera.up);
    if (camera.fovY !== undefined && !(typeof camera.fovY === 'number' && camera.fovY > 0 && camera.fovY < 180)) {
      fail(`camera.fovY must be a number of degrees between 0 and 180; got ${JSON.stringify(camera.fovY)}`);
    }
    for (const key of ['near', 'far'] as const) {
      const v = camera[key];
      if (v !== undefined && !(typeof v === 'number' && Number.isFinite(v) && v > 0)) fail(`camera.${key} must be a positive number; got ${JSON.stringify(v)}`);
    }
    if (camera.near !== undefined && camera.far !== undefined && !(camera.far > camera.near)) fail('camera.far must be greater than camera.near');
    if (camera.projection !== undefined) oneOf('camera.projection', camera.projection, ['perspective', 'orthographic']);
    if (camera.orthoHeight !== undefined && !(typeof camera.orthoHeight === 'number' && camera.orthoHeight > 0)) {
      fail(`camera.orthoHeight must be a positive number; got ${JSON.stringify(camera.orthoHeight)}`);
    }
  }
}

/** Checks a mesh's types and array lengths; the C++ loader checks the indices. */
export function checkMesh(mesh: MeshInput): MeshInput {
  const bad = (message: string): never => {
    throw new Error(`loadMesh: ${message}`);
  };
  if (!mesh || typeof mesh !== 'object') bad('expected { positions: Float32Array, indices: Uint32Array, ... }');
  const floats = (name: 'positions' | 'normals' | 'colors' | 'uvs', required: boolean): Float32Array | undefined => {
    const value: unknown = mesh[name];
    if (value === undefined || value === null) return required ? bad(`${name} is missing`) : undefined;
    if (value instanceof Float32Array) return value;
    if (Array.isArray(value) && value.every((v) => typeof v === 'number')) return Float32Array.from(value);
    return bad(`${name} must be a Float32Array`);
  };
  const positions = floats('positions', true)!;
  if (positions.length === 0 || positions.length % 3) bad(`positions has ${positions.length} numbers; expected 3 per vertex`);
  const vertices = positions.length / 3;
  let indices: unknown = mesh.indices;
  if (indices === undefined || indices === null) bad('indices is missing');
  if (Array.isArray(indices) && indices.every((v) => Number.isInteger(v) && v >= 0)) indices = Uint32Array.from(indices);
  if (!(indices instanceof Uint32Array)) bad('indices must be a Uint32Array');
  const idx = indices as Uint32Array;
  if (idx.length === 0 || idx.length % 3) bad(`indices has ${idx.length} entries; expected 3 per triangle`);
  const out: MeshInput = { positions, indices: idx };
  for (const [name, per] of [['normals', 3], ['colors', 3], ['uvs', 2]] as const) {
    const array = floats(name, false);
    if (!array) continue;
    if (array.length !== vertices * per) bad(`${name} has ${array.length} numbers; expected ${per} per vertex (${vertices * per})`);
    out[name] = array;
  }
  return out;
}

// ---- bench -------------------------------------------------------------------
// Frames back to back: the render thread renders as soon as a buffer is free and
// the main thread presents each frame as it arrives, so the time between two
// presentations is the time per frame of the whole pipeline, presenting included.
function bench(demo: Demo, frames: number): Promise<BenchResult> {
  const { presenter, renderer } = demo;
  const warmup = 2; // frames rendered before the benchmark began
  const periods: number[] = [];
  const render: number[] = [];
  const stageNames = [...STAGES, 'present'];
  const stages: number[][] = stageNames.map(() => []);
  let previous = -1;
  let seen = 0;

  return new Promise<BenchResult>((resolve) => {
    const stop = presenter.onPresent((frame, presentMs, time) => {
      seen++;
      if (seen > warmup) {
        if (previous >= 0) periods.push(time - previous);
        render.push(frame.frameMs);
        STAGES.forEach((s, i) => stages[i].push(frame.ms[s]));
        stages[STAGES.length].push(presentMs);
      }
      previous = seen > warmup ? time : -1;
      if (periods.length >= frames) finish();
    });
    const finish = () => {
      stop();
      presenter.immediate = false;
      renderer.run(demo.state.continuous);
      const medianMs = quantile(periods, 0.5);
      const result: BenchResult = {
        medianMs,
        p95Ms: quantile(periods, 0.95),
        fps: medianMs > 0 ? 1000 / medianMs : 0,
        stages: Object.fromEntries(stageNames.map((name, i) => [name, quantile(stages[i], 0.5)])),
        frames: periods.length,
        renderMs: quantile(render, 0.5),
      };
      resolve(result);
    };
    presenter.immediate = true;
    presenter.flush();
    renderer.run(true);
  });
}

function quantile(values: number[], q: number): number {
  if (!values.length) return 0;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}
