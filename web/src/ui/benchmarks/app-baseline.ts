// The benchmark's `webgl2-app` row: WebGL2 as an application uses it
// (engine/baselines/webgl2-app.ts), on the page's own thread, from a copy of the
// scene the pipeline shows in a module of its own, measured as window.easel
// measures the pipeline: frames back to back after a warm-up, and the error
// against the exact reference with the same figures (its module's reference and
// error), the whole picture read back once, outside the timed frames.
//
// While it measures, the page's thread is busy: the render thread, whose frames
// wait to be presented, stops once it has filled the two buffers it has, and the
// warm-up lets those frames pass before the timed ones begin.
import { WebGL2App } from '../../engine/baselines/webgl2-app';
import { EaselCore } from '../../engine/core';
import { SHAPE_TESSELLATION, fetchBytes, fetchModelIndex, isShape } from '../../engine/models';
import type { Options } from '../../engine/options';
import type { OutsideRenderer } from './measure.js';

/** At least this long, and two frames, of warm-up before each timed run. */
const WARMUP_MS = 400;

declare global {
  interface Window {
    /** The renderers outside the pipeline the benchmark measures, by their row's name. */
    easelBaselines?: Record<string, OutsideRenderer>;
  }
}

/** Offers the page's renderers outside the pipeline to the benchmark (measure.js). */
export function registerBaselines(): void {
  if (typeof OffscreenCanvas === 'undefined' || typeof WebGL2RenderingContext === 'undefined') return;
  window.easelBaselines = { 'webgl2-app': new AppBaseline() };
}

export class AppBaseline implements OutsideRenderer {
  private core: Promise<EaselCore> | null = null;
  private app: WebGL2App | null = null;
  private shown: { core: EaselCore; app: WebGL2App } | null = null;
  private model = ''; // the model in its module, with its tessellation
  private picture: Uint8ClampedArray | null = null;

  /** The pipeline's scene in its own module: the model (loaded again only when it
   * is another), the row's options and the page's camera. */
  async show(scene: Parameters<OutsideRenderer['show']>[0]): Promise<void> {
    const { model, tessellation, options, camera } = scene;
    if (options.shading !== 'gouraud') throw new Error(`webgl2-app draws Gouraud only, not ${options.shading}`);
    this.shown = null;
    this.picture = null;
    const core = await (this.core ??= EaselCore.create(new URL('wasm/', document.baseURI).href, false));
    const key = `${model}:${tessellation ?? ''}`;
    if (key !== this.model) {
      this.model = '';
      await loadModel(core, model, tessellation);
      this.model = key;
    }
    const { width, height, zbuffer = true, cull = true, background = [0, 0, 0] } = options;
    const look: Options = { width, height, shading: 'gouraud', zbuffer, cull, debug: 'none', background, camera };
    core.set(look);
    const app = (this.app ??= new WebGL2App());
    app.pose(core, { zbuffer, cull, background });
    this.shown = { core, app };
  }

  async bench(frames: number): Promise<Awaited<ReturnType<OutsideRenderer['bench']>>> {
    const { app } = this.need();
    const start = performance.now();
    for (let i = 0; i < 2 || performance.now() - start < WARMUP_MS; i++) app.draw();
    const periods = new Float64Array(frames);
    let before = performance.now();
    for (let i = 0; i < frames; i++) {
      app.draw();
      const now = performance.now();
      periods[i] = now - before;
      before = now;
    }
    periods.sort();
    // As window.easel.bench() takes them: the value at rank floor(q * n).
    const quantile = (q: number) => periods[Math.min(frames - 1, Math.floor(q * frames))];
    const medianMs = quantile(0.5);
    return {
      medianMs,
      p95Ms: quantile(0.95),
      fps: medianMs > 0 ? 1000 / medianMs : 0,
      stages: {},
      frames,
      renderMs: medianMs,
    };
  }

  async pixels(): Promise<{ width: number; height: number; rgba: Uint8ClampedArray }> {
    const { app } = this.need();
    this.picture ??= app.picture();
    return { width: app.canvas.width, height: app.canvas.height, rgba: this.picture };
  }

  /** The picture against its module's exact reference of the same scene. It cannot
   * say which triangle won a pixel, so depth order is not measured (-1). */
  async error(): Promise<Awaited<ReturnType<OutsideRenderer['error']>>> {
    const { core } = this.need();
    const { rgba } = await this.pixels();
    core.referenceRender();
    const { coverage, maxDiff, meanDiff, psnr } = core.pictureError(rgba);
    return { coverage, maxDiff, meanDiff, psnr, depthOrder: -1 };
  }

  stats(): ReturnType<OutsideRenderer['stats']> {
    const { core, app } = this.need();
    const triangles = app.triangles;
    return {
      trianglesIn: triangles,
      trianglesDrawn: triangles,
      heapBytes: core.stats().heapBytes,
      streams: [],
      streamBytes: 0,
    };
  }

  /** How many buffers its WebGL2 program has filled: once per model, never per frame. */
  get uploads(): number {
    return this.app?.uploads ?? 0;
  }

  private need(): { core: EaselCore; app: WebGL2App } {
    if (!this.shown) throw new Error('webgl2-app: no scene shown yet (show() first)');
    return this.shown;
  }
}

/** A model by its name, as the render thread loads it (worker/requests.ts): a shape
 * generated by the module, or a file of this deployment's models/index.json. */
async function loadModel(core: EaselCore, name: string, tessellation?: number): Promise<void> {
  if (isShape(name)) {
    core.loadShape(name, tessellation ?? (SHAPE_TESSELLATION[name] || undefined));
    return;
  }
  const entry = (await fetchModelIndex(document.baseURI)).find((m) => m.name === name);
  if (!entry) throw new Error(`webgl2-app: the model '${name}' is not in this deployment`);
  core.loadModel(await fetchBytes(new URL(entry.url, document.baseURI)));
}
