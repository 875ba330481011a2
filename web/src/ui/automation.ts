// window.easel: the one interface that tests, benchmarks, graders and outside tools
// drive (docs/design.md, The automation surface). It is a boundary, so it checks what it
// is given and says clearly what was wrong; the pipeline behind it trusts it.
import type { Demo } from './demo';
import { SHAPES, STAGES, type MeshInput, type Stats } from '../engine/core';
import { isShape } from '../engine/models';
import type { PixelStory } from '../engine/pixel-story';
import { studentAutomation, type EaselStudent } from './student-automation';
import { studentHost } from '../engine/page/student-host';
import { checkOptions, checkSize, type CameraOptions, type Options } from '../engine/options';
import {
  PROFILE_ROWS,
  profileOf,
  type ErrorFigures,
  type FramePath,
  type InitInfo,
  type LoadResult,
  type OverdrawResult,
} from '../engine/protocol';

export interface BenchResult {
  medianMs: number;
  p95Ms: number;
  fps: number;
  stages: Record<string, number>;
  frames: number;
  /** The render thread's own time per frame (median), without waiting or presenting. */
  renderMs: number;
}

export interface EaselStats extends Stats {
  presentedFrames: number;
  renderedFrames: number;
  path: FramePath;
}

export interface Easel {
  ready: Promise<void>;
  models(): string[];
  /** A model by name; a generated shape at another tessellation with { tessellation }. */
  load(name: string, options?: { tessellation?: number }): Promise<LoadResult>;
  loadMesh(mesh: MeshInput): Promise<LoadResult>;
  set(options: Options): void;
  /** The most threads set({ threads }) takes: the cores where the page is
   * cross-origin isolated (at most 8), else 1. */
  availableThreads(): number;
  variants(stage: string): string[];
  bench(frames: number): Promise<BenchResult>;
  pixels(): Promise<{ width: number; height: number; rgba: Uint8ClampedArray }>;
  overdraw(): Promise<OverdrawResult>;
  /** The error of the frame as drawn now against the exact reference; null in wireframe. */
  error(): Promise<ErrorFigures | null>;
  stats(): EaselStats;
  /** The camera the picture is seen from: as the last load fitted it, set() gave it or a drag left it
   * (without near and far unless they were given: the core fits them to the scene). */
  camera(): CameraOptions;
  /** Resolves once a frame showing every change made so far is on the canvas. */
  frame(): Promise<void>;
  /** The story of pixel (x, y), row 0 at the top, in the frame shown (engine/pixel-story.ts). */
  inspect(x: number, y: number): Promise<PixelStory>;
  /** The code panel, driven without the keyboard (student-automation.ts). */
  student: EaselStudent;
}

export { registerPanel, type EaselStudent, type StudentPanel } from './student-automation';

declare global {
  interface Window {
    easel: Easel;
  }
}

const PRESENT_TIMEOUT_MS = 30_000;
const EMPTY_STATS: Stats = {
  trianglesIn: 0,
  trianglesDrawn: 0,
  pixelsWritten: 0,
  allocationsLastFrame: 0,
  heapBytes: 0,
  streamBytes: 0,
  streams: [],
  threads: 1,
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
  const models = (): string[] => (info ? [...SHAPES, ...info.models.map((m) => m.name)] : [...SHAPES]);

  const framePresented = async (): Promise<void> => {
    const { demo } = need();
    let timer = 0;
    const timeout = new Promise<never>((_, reject) => {
      timer = window.setTimeout(
        () =>
          reject(
            new Error(
              `no frame was presented within ${PRESENT_TIMEOUT_MS / 1000} s (is the page hidden, or did rendering fail?)`,
            ),
          ),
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

    async load(name, options = {}) {
      await ready;
      if (typeof name !== 'string' || !models().includes(name)) {
        throw new Error(`load: unknown model ${JSON.stringify(name)}; the models are: ${models().join(', ')}`);
      }
      return need().demo.load(name, checkTessellation(name, options));
    },

    async loadMesh(mesh) {
      await ready;
      return need().demo.loadMesh(checkMesh(mesh));
    },

    set(options) {
      const { demo, info } = need();
      try {
        checkOptions(options);
        checkSize(options);
        checkThreads(options, info.threads);
      } catch (error) {
        throw new Error(`set: ${(error as Error).message}`);
      }
      void demo.set(options).catch(() => {});
    },

    availableThreads() {
      return need().info.threads;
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

    async error() {
      await ready;
      return need().demo.renderer.error();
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

    camera() {
      return need().demo.orbit.camera();
    },

    async frame() {
      await ready;
      await framePresented();
    },

    async inspect(x, y) {
      await ready;
      const { demo } = need();
      if (!demo.presenter.presentedFrames) throw new Error('inspect: no frame is shown yet; await easel.frame() first');
      await framePresented();
      return demo.renderer.inspect(x, y);
    },

    student: studentAutomation(ready, () => {
      const { demo } = need();
      return studentHost(demo.renderer, demo.presenter);
    }),
  };
  // The host watches for runaway stages from the start, panel or no panel.
  ready.then(() => studentHost(demo!.renderer, demo!.presenter)).catch(() => {});
  window.easel = easel;
  return easel;
}

// ---- checks at the boundary ---------------------------------------------------
// Options are checked by checkOptions (options.ts), the same check the render
// thread makes; meshes here.

/** The tessellation load() was given: a whole number for a generated shape, or none. */
function checkTessellation(name: string, options: { tessellation?: number }): number | undefined {
  const t = options?.tessellation;
  if (t === undefined) return undefined;
  if (!isShape(name))
    throw new Error(
      `load: '${name}' is a model file; only the generated shapes (${SHAPES.join(', ')}) take a tessellation`,
    );
  if (!Number.isInteger(t) || t < 1 || t > 256)
    throw new Error(`load: tessellation must be a whole number from 1 to 256, not ${JSON.stringify(t)}`);
  return t;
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
  if (positions.length === 0 || positions.length % 3)
    bad(`positions has ${positions.length} numbers; expected 3 per vertex`);
  const vertices = positions.length / 3;
  let indices: unknown = mesh.indices;
  if (indices === undefined || indices === null) bad('indices is missing');
  if (Array.isArray(indices) && indices.every((v) => Number.isInteger(v) && v >= 0))
    indices = Uint32Array.from(indices);
  if (!(indices instanceof Uint32Array)) bad('indices must be a Uint32Array');
  const idx = indices as Uint32Array;
  if (idx.length === 0 || idx.length % 3) bad(`indices has ${idx.length} entries; expected 3 per triangle`);
  const out: MeshInput = { positions, indices: idx };
  for (const [name, per] of [
    ['normals', 3],
    ['colors', 3],
    ['uvs', 2],
  ] as const) {
    const array = floats(name, false);
    if (!array) continue;
    if (array.length !== vertices * per)
      bad(`${name} has ${array.length} numbers; expected ${per} per vertex (${vertices * per})`);
    out[name] = array;
  }
  return out;
}

// ---- bench -------------------------------------------------------------------
// Frames back to back: the render thread renders as soon as a buffer is free and
// the main thread presents each frame as it arrives, so the time between two
// presentations is the time per frame of the whole pipeline, presenting included.
// The samples go into arrays made before the first frame: timing allocates nothing.

function bench(demo: Demo, frames: number): Promise<BenchResult> {
  const { presenter, renderer } = demo;
  const warmup = 2; // frames rendered before the benchmark began
  const periods = new Float64Array(frames);
  const render = new Float64Array(frames + 1);
  const stages = PROFILE_ROWS.map(() => new Float64Array(frames + 1));
  const row = new Float64Array(PROFILE_ROWS.length);
  let n = 0; // periods measured
  let samples = 0; // frames sampled: one more than periods
  let previous = -1;
  let seen = 0;

  return new Promise<BenchResult>((resolve) => {
    const stop = presenter.onPresent((frame, presentMs, time) => {
      seen++;
      if (seen <= warmup) return;
      if (previous >= 0) periods[n++] = time - previous;
      previous = time;
      render[samples] = frame.frameMs;
      profileOf(frame, presentMs, row);
      for (let s = 0; s < PROFILE_ROWS.length; s++) stages[s][samples] = row[s];
      samples++;
      if (n >= frames) finish();
    });
    const finish = () => {
      stop();
      presenter.immediate = false;
      renderer.run(demo.state.continuous);
      const medianMs = quantile(periods, n, 0.5);
      resolve({
        medianMs,
        p95Ms: quantile(periods, n, 0.95),
        fps: medianMs > 0 ? 1000 / medianMs : 0,
        stages: Object.fromEntries(PROFILE_ROWS.map((name, i) => [name, quantile(stages[i], samples, 0.5)])),
        frames: n,
        renderMs: quantile(render, samples, 0.5),
      });
    };
    presenter.immediate = true;
    presenter.flush();
    renderer.run(true);
  });
}

/** The q-quantile of the first `count` values. */
function quantile(values: Float64Array, count: number, q: number): number {
  if (!count) return 0;
  const sorted = values.slice(0, count).sort();
  return sorted[Math.min(count - 1, Math.floor(q * count))];
}

/** Throws when options.threads is more than the page can draw on, saying how many it can. */
function checkThreads(options: Options, most: number): void {
  const n = options.threads;
  if (n === undefined || n <= most) return;
  const why = most === 1 ? 'the page is not cross-origin isolated, so it draws on one' : `the page can draw on ${most}`;
  throw new Error(`threads: ${n} is more than ${most} (${why})`);
}
