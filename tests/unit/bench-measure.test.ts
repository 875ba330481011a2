// The row measurement that runs in the page, against a stand-in window.easel, and
// the plans that make its rows.
import { afterEach, describe, expect, test } from 'vitest';
import { measureRow, type RowSpec } from '../../web/src/ui/benchmarks/measure.js';
import { BACKGROUND, PLANS, planRows, rendererNames } from '../../web/src/ui/benchmarks/plan.js';

const BG = BACKGROUND;

/** 2 × 2 pictures as RGBA bytes, from [r, g, b] per pixel. */
const picture = (...pixels: number[][]) => new Uint8ClampedArray(pixels.flatMap((p) => [...p, 255]));

/** A window.easel that records what it is asked, and shows `pictures[raster]`. */
function standIn(pictures: Record<string, Uint8ClampedArray> = {}) {
  const log: string[] = [];
  let raster = '';
  let threads = 1;
  let drawn = ''; // the raster of the last frame drawn, whose figures stats() gives
  const easel = {
    async load(name: string, options?: { tessellation?: number }) {
      log.push(`load ${name}${options?.tessellation ? ` at ${options.tessellation}` : ''}`);
    },
    set(options: { raster?: string; shading?: string; threads?: number }) {
      raster = options.raster ?? raster;
      threads = options.threads ?? threads;
      log.push(`set ${options.shading} ${raster}`);
    },
    async frame() {
      drawn = raster;
    },
    async bench(frames: number) {
      drawn = raster;
      log.push(`bench ${frames}`);
      return { medianMs: 4, p95Ms: 5, fps: 250, stages: { raster: 2 }, frames, renderMs: 3 };
    },
    stats: () => ({
      trianglesIn: 2256,
      trianglesDrawn: 1054,
      heapBytes: 2 ** 26,
      streams: ['position', 'color'],
      threads: drawn === 'webgl2' ? 1 : threads, // the browser draws that one's raster
    }),
    availableThreads: () => 2,
    async error() {
      log.push('error');
      return { coverage: 0.001, maxDiff: 5, meanDiff: 0.1, psnr: 40, depthOrder: -1 };
    },
    async pixels() {
      drawn = raster;
      return { width: 2, height: 2, rgba: pictures[raster] };
    },
    camera: () => ({ eye: [0, 0.8, 3], target: [0, 0, 0] }),
  };
  (globalThis as any).window = { easel };
  return log;
}

/** A renderer outside the pipeline, registered as the page registers webgl2-app, logging into `log`. */
function outsideStandIn(log: string[], rgba: Uint8ClampedArray) {
  (globalThis as any).window.easelBaselines = {
    'webgl2-app': {
      async show(scene: { model: string; options: { shading: string }; camera: { eye: number[] } }) {
        log.push(`show ${scene.model} ${scene.options.shading} from ${scene.camera.eye.join(' ')}`);
      },
      async bench(frames: number) {
        log.push(`app bench ${frames}`);
        return { medianMs: 2, p95Ms: 3, fps: 500, stages: {}, frames, renderMs: 2 };
      },
      async pixels() {
        return { width: 2, height: 2, rgba };
      },
      async error() {
        log.push('app error');
        return { coverage: 0.002, maxDiff: 7, meanDiff: 0.2, psnr: 45, depthOrder: -1 };
      },
      stats: () => ({ trianglesIn: 2256, trianglesDrawn: 2256, heapBytes: 2 ** 25, streams: [], streamBytes: 0 }),
    },
  };
}

afterEach(() => {
  delete (globalThis as any).window;
});

const spec = (fields: Partial<RowSpec> = {}): RowSpec => ({
  model: 'teapot',
  load: true,
  mode: 'gouraud',
  renderer: 'easel:dda',
  width: 800,
  height: 600,
  background: BG,
  budgetMs: 100,
  minFrames: 5,
  maxFrames: 200,
  probeFrames: 2,
  error: true,
  versusWebgl2: false,
  ...fields,
});

describe('measureRow', () => {
  test('loads, sets the variant, and runs as many frames as fill the budget', async () => {
    const log = standIn();
    const row = await measureRow(spec());
    // The probe's 4 ms a frame: 25 frames fill 100 ms.
    expect(log).toEqual(['load teapot', 'set gouraud dda', 'bench 2', 'bench 25', 'error']);
    expect(row).toMatchObject({
      model: 'teapot',
      triangles: 2256,
      mode: 'gouraud',
      renderer: 'easel:dda',
      medianMs: 4,
      fps: 250,
      frames: 25,
      heapBytes: 2 ** 26,
    });
    expect(row.error).toEqual({ coverage: 0.001, maxDiff: 5, meanDiff: 0.1, psnr: 40 });
    expect(row.depthOrder).toBeNull(); // -1: this renderer cannot say which triangle won
    expect(row.versusWebgl2).toBeNull();
  });

  test('draws a row on every thread the page has, and an @n row on n of them, as the exact variant', async () => {
    const log = standIn({ halfspace: picture([1, 2, 3]), webgl2: picture([1, 2, 3]) });
    // The figures against WebGL2 draw a frame of its own after the timed ones: not the one counted.
    const versus = { versusWebgl2: true };
    expect(await measureRow(spec({ renderer: 'easel:halfspace', ...versus }))).toMatchObject({ threads: 2 });
    expect(await measureRow(spec({ renderer: 'easel:halfspace@1', load: false, ...versus }))).toMatchObject({
      renderer: 'easel:halfspace@1',
      threads: 1,
    });
    expect(log.filter((l) => l.startsWith('set gouraud halfspace'))).toHaveLength(4);
  });

  test('loads a teapot of the cost-against-work ladder at its tessellation', async () => {
    const log = standIn();
    const row = await measureRow(spec({ model: 'teapot-12', tessellation: 12 }));
    expect(log[0]).toBe('load teapot at 12');
    expect(row).toMatchObject({ model: 'teapot-12', tessellation: 12 });
  });

  test('keeps the frame count between its bounds, and loads only when told', async () => {
    const log = standIn();
    await measureRow(spec({ load: false, budgetMs: 10_000 }));
    expect(log).toEqual(['set gouraud dda', 'bench 2', 'bench 200', 'error']);
    standIn();
    expect((await measureRow(spec({ budgetMs: 0 }))).frames).toBe(5);
  });

  test('asks for no reference in wireframe', async () => {
    const log = standIn();
    const row = await measureRow(spec({ mode: 'wireframe' }));
    expect(log).not.toContain('error');
    expect(row.error).toBeNull();
  });

  test('measures against the WebGL2 picture with the reference error definitions', async () => {
    standIn({
      dda: picture(BG, BG, [200, 0, 0], [10, 10, 10]),
      // Pixel 1 is covered in this picture only (one off the background in blue);
      // pixel 3 differs by 2 in red.
      webgl2: picture(BG, [BG[0], BG[1], BG[2] + 1], [200, 0, 0], [12, 10, 10]),
    });
    const { versusWebgl2 } = await measureRow(spec({ versusWebgl2: true }));
    expect(versusWebgl2!.coverage).toBe(0.25);
    expect(versusWebgl2!.maxDiff).toBe(2);
    expect(versusWebgl2!.meanDiff).toBe(3 / 12);
    expect(versusWebgl2!.psnr).toBeCloseTo(10 * Math.log10((255 * 255) / (5 / 12)), 10);
  });

  test('gives equal pictures an infinite PSNR, and WebGL2 no figures against itself', async () => {
    const same = picture(BG, [1, 2, 3], BG, BG);
    standIn({ halfspace: same, webgl2: same });
    expect((await measureRow(spec({ renderer: 'easel:halfspace', versusWebgl2: true }))).versusWebgl2).toEqual({
      coverage: 0,
      maxDiff: 0,
      meanDiff: 0,
      psnr: Infinity,
    });
    const log = standIn({ webgl2: same });
    expect((await measureRow(spec({ renderer: 'webgl2', versusWebgl2: true }))).versusWebgl2).toBeNull();
    expect(log.filter((l) => l.startsWith('set'))).toEqual(['set gouraud webgl2']);
  });
});

describe('measureRow, for a renderer outside the pipeline', () => {
  test('shows the scene in the pipeline and hands it over with the page’s camera, then measures that renderer', async () => {
    const same = picture(BG, [1, 2, 3], BG, BG);
    const log = standIn({ webgl2: same });
    outsideStandIn(log, same);
    const row = await measureRow(spec({ renderer: 'webgl2-app', versusWebgl2: true }));
    // The probe's 2 ms a frame: 50 frames fill 100 ms.
    expect(log).toEqual([
      'load teapot',
      'set gouraud halfspace',
      'show teapot gouraud from 0 0.8 3',
      'app bench 2',
      'app bench 50',
      'app error',
      'set gouraud webgl2',
      'set gouraud halfspace',
    ]);
    expect(row).toMatchObject({ renderer: 'webgl2-app', triangles: 2256, medianMs: 2, frames: 50, depthOrder: null });
    expect(row.error).toEqual({ coverage: 0.002, maxDiff: 7, meanDiff: 0.2, psnr: 45 });
    expect(row.versusWebgl2).toMatchObject({ coverage: 0, psnr: Infinity }); // its picture against WebGL2's
  });

  test('hands over a teapot of the ladder by its shape and tessellation', async () => {
    const log = standIn();
    outsideStandIn(log, picture(BG, BG, BG, BG));
    await measureRow(spec({ model: 'teapot-12', tessellation: 12, renderer: 'webgl2-app' }));
    expect(log.slice(0, 3)).toEqual(['load teapot at 12', 'set gouraud halfspace', 'show teapot gouraud from 0 0.8 3']);
  });
});

describe('plans', () => {
  const models = ['teapot', 'spot', 'bunny', 'dragon-11k', 'dragon-48k', 'dragon-202k', 'dragon'];
  const renderers = ['easel:halfspace', 'easel:dda', 'canvas2d', 'webgl2'];

  test('name the renderers: the pipeline variants, then the browser APIs', () => {
    expect(rendererNames(['dda', 'halfspace', 'webgl2', 'canvas2d'])).toEqual([
      'easel:dda',
      'easel:halfspace',
      'canvas2d',
      'webgl2',
    ]);
  });

  test('name the exact variant on one thread beside it where the page has more', () => {
    expect(rendererNames(['dda', 'halfspace', 'webgl2'], [], 2)).toEqual([
      'easel:dda',
      'easel:halfspace',
      'easel:halfspace@1',
      'webgl2',
    ]);
    expect(rendererNames(['dda', 'halfspace'], [], 1)).toEqual(['easel:dda', 'easel:halfspace']);
  });

  test('name the renderers outside the pipeline the page offers last, and only those the plan knows', () => {
    expect(rendererNames(['halfspace', 'webgl2'], ['webgl2-app', 'webgl9'])).toEqual([
      'easel:halfspace',
      'webgl2',
      'webgl2-app',
    ]);
  });

  test('measure webgl2-app in Gouraud alone, on every model', () => {
    const { rows } = planRows(PLANS.full, { renderers: [...renderers, 'webgl2-app'], models });
    const app = rows.filter((r) => r.renderer === 'webgl2-app');
    expect(new Set(app.map((r) => r.mode))).toEqual(new Set(['gouraud']));
    expect(new Set(app.map((r) => r.model))).toEqual(new Set(rows.map((r) => r.model)));
    expect(rows.filter((r) => r.renderer === 'webgl2').length).toBeGreaterThan(app.length);
  });

  test('load each model once, on its first row', () => {
    const { rows } = planRows(PLANS.quick, { renderers, models });
    const loads = rows.filter((r) => r.load).map((r) => r.model);
    expect(loads).toEqual([...new Set(rows.map((r) => r.model))]);
    expect(rows.every((r) => r.versusWebgl2 && r.error && r.width === 800 && r.height === 600)).toBe(true);
    expect(rows.filter((r) => r.tessellation).map((r) => r.model)).toContain('teapot-12');
  });

  test('cover every renderer on the models of the paper, and the whole dragon in the full set', () => {
    const { rows } = planRows(PLANS.full, { renderers, models });
    for (const model of ['teapot', 'spot', 'bunny', 'dragon']) {
      for (const renderer of renderers)
        expect(
          rows.some((r) => r.model === model && r.renderer === renderer && r.mode === 'gouraud'),
          `${model} ${renderer}`,
        ).toBe(true);
    }
    expect(rows.filter((r) => r.mode === 'textured').map((r) => r.model)).toEqual(renderers.map(() => 'spot'));
  });

  test('leave out what the page lacks, and keep a plan to its own renderers', () => {
    const { rows, missing } = planRows(PLANS.tiny, { renderers: ['easel:halfspace', 'canvas2d'], models: ['spot'] });
    expect(rows).toEqual([]);
    expect(missing).toEqual(['teapot']);
    const tiny = planRows(PLANS.tiny, { renderers, models }).rows;
    expect(tiny.map((r) => `${r.renderer} ${r.load}`)).toEqual(['easel:halfspace true', 'canvas2d false']);
    expect(tiny.every((r) => r.versusWebgl2)).toBe(true);
  });
});
