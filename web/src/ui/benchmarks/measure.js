// One row of the benchmark, measured in the page through window.easel: the frame
// rate of one model in one mode with one renderer, its error against the exact
// reference and against the WebGL2 picture of the same scene, and its memory.
//
// Self-contained on purpose: Node hands it to the page as source
// (page.evaluate(measureRow, spec)) and the Benchmarks view calls it directly, so it
// uses nothing but window.easel, the renderers outside the pipeline the page
// registers (window.easelBaselines), and what it defines inside itself.
// @ts-check

/**
 * The error of a picture: the share of pixels whose coverage differs, the largest
 * and the mean absolute colour difference (0 to 255 per channel), and the PSNR in dB
 * (Infinity for equal pictures; null once written as JSON, which has no infinity).
 * @typedef {object} PictureError
 * @property {number} coverage
 * @property {number} maxDiff
 * @property {number} meanDiff
 * @property {number | null} psnr
 */

/**
 * One row to measure (plan.js makes them).
 * @typedef {object} RowSpec
 * @property {string} model
 * @property {number} [tessellation] The teapot at this tessellation, made by the module and loaded as a mesh.
 * @property {boolean} load Load the model first (the first row of each model).
 * @property {string} mode
 * @property {string} renderer `easel:<variant>` (on every thread; `easel:<variant>@n` on n), `canvas2d`, `webgl2`, or one outside the pipeline (`webgl2-app`).
 * @property {number} width
 * @property {number} height
 * @property {number[]} background
 * @property {number} budgetMs Frames: enough to fill the budget, within min and max, after a probe run.
 * @property {number} minFrames
 * @property {number} maxFrames
 * @property {number} probeFrames
 * @property {boolean} error Measure against the exact reference (never in wireframe, which has none).
 * @property {boolean} versusWebgl2
 */

/**
 * A renderer outside the pipeline (app-baseline.ts): it draws the scene the
 * pipeline shows, from its own copy, on its own canvas, and answers bench(),
 * pixels(), error() and stats() as window.easel does for the pipeline.
 * @typedef {object} OutsideRenderer
 * @property {(scene: { model: string, tessellation?: number, options: import('../../engine/options.js').Options, camera: import('../../engine/options.js').CameraOptions }) => Promise<void>} show
 * @property {(frames: number) => Promise<{ medianMs: number, p95Ms: number, fps: number, stages: Record<string, number>, frames: number, renderMs: number }>} bench
 * @property {() => Promise<{ width: number, height: number, rgba: Uint8ClampedArray }>} pixels
 * @property {() => Promise<{ coverage: number, maxDiff: number, meanDiff: number, psnr: number, depthOrder: number } | null>} error
 * @property {() => { trianglesIn: number, trianglesDrawn: number, heapBytes: number, streams: string[], streamBytes: number }} stats
 */

/**
 * One measured row, as latest.json holds it: the fields, then extras.
 * @typedef {object} Row
 * @property {string} model
 * @property {number} triangles
 * @property {string} mode
 * @property {string} renderer
 * @property {number | null} threads What the pipeline's raster stage drew on (null: a renderer outside it).
 * @property {number} medianMs
 * @property {number} p95Ms
 * @property {number} fps
 * @property {Record<string, number>} stages
 * @property {PictureError | null} error
 * @property {number} heapBytes
 * @property {number | null} depthOrder Pixels both pictures cover where this one kept a triangle the reference hides.
 * @property {PictureError | null} versusWebgl2
 * @property {string[]} streams
 * @property {number} streamBytes What the list, the frame's streams and the framebuffers hold, in bytes.
 * @property {number} trianglesDrawn
 * @property {number} frames
 * @property {number} renderMs
 * @property {number} [tessellation]
 */

/**
 * @param {RowSpec} spec
 * @returns {Promise<Row>}
 */
export async function measureRow(spec) {
  const easel = window.easel;

  // The error of one picture against another, with the definitions of the
  // reference's (wasm/src/reference/error.cpp): a pixel is covered when it is not
  // the background colour, and `coverage` is the share of pixels covered in exactly
  // one of the two; the colour figures are over r, g and b of every pixel.
  /**
   * @param {Uint8ClampedArray} a
   * @param {Uint8ClampedArray} b
   * @param {number[]} background
   * @returns {PictureError}
   */
  function pictureError(a, b, background) {
    const [r, g, bl] = background;
    let coverageDiffers = 0,
      worst = 0,
      sum = 0,
      sumSquares = 0;
    for (let i = 0; i < a.length; i += 4) {
      const mine = a[i] !== r || a[i + 1] !== g || a[i + 2] !== bl;
      const theirs = b[i] !== r || b[i + 1] !== g || b[i + 2] !== bl;
      if (mine !== theirs) coverageDiffers++;
      for (let c = 0; c < 3; c++) {
        const d = Math.abs(a[i + c] - b[i + c]);
        if (d > worst) worst = d;
        sum += d;
        sumSquares += d * d;
      }
    }
    const pixels = a.length / 4;
    const samples = 3 * pixels;
    return {
      coverage: coverageDiffers / pixels,
      maxDiff: worst,
      meanDiff: sum / samples,
      psnr: sumSquares === 0 ? Infinity : 10 * Math.log10((255 * 255) / (sumSquares / samples)),
    };
  }

  // A renderer outside the pipeline draws from its own copy of the scene, while the
  // pipeline shows the same scene with its exact raster.
  const outside = window.easelBaselines?.[spec.renderer] ?? null;
  const raster = outside ? 'halfspace' : spec.renderer.replace(/^easel:/, '').replace(/@\d+$/, '');
  // `easel:<variant>@n` on n threads, any other on every one the page has.
  const pinned = /@(\d+)$/.exec(spec.renderer);
  const threads = pinned ? Number(pinned[1]) : easel.availableThreads();
  /** @type {import('../../engine/options.js').Options} */
  const options = {
    width: spec.width,
    height: spec.height,
    // A plan's mode is a shading name; set() checks it and throws on any other.
    shading: /** @type {import('../../engine/options.js').Shading} */ (spec.mode),
    raster,
    zbuffer: true,
    cull: true,
    debug: 'none',
    background: spec.background,
    threads,
  };
  const renderer = outside ?? easel;

  // The WebGL2 picture of the same frame, compared with this renderer's.
  async function versusWebgl2() {
    const mine = await renderer.pixels();
    easel.set({ ...options, raster: 'webgl2' });
    const theirs = await easel.pixels();
    easel.set(options);
    return pictureError(mine.rgba, theirs.rgba, spec.background);
  }

  if (spec.load) {
    // The cost-against-work ladder's teapots are named teapot-<n>.
    if (spec.tessellation) await easel.load('teapot', { tessellation: spec.tessellation });
    else await easel.load(spec.model);
  }
  easel.set(options);
  await easel.frame();
  if (outside) {
    const model = spec.tessellation ? 'teapot' : spec.model;
    await outside.show({ model, tessellation: spec.tessellation, options, camera: easel.camera() });
  }
  // A short run first, to pick a frame count that fills the time budget.
  const probe = await renderer.bench(spec.probeFrames);
  const frames = Math.round(
    Math.min(spec.maxFrames, Math.max(spec.minFrames, spec.budgetMs / Math.max(probe.medianMs, 0.01))),
  );
  const timing = await renderer.bench(frames);
  const stats = renderer.stats();
  const drawnOn = outside ? null : easel.stats().threads; // before the frames the error figures draw
  const measured = spec.error && spec.mode !== 'wireframe' ? await renderer.error() : null;
  const versus = spec.versusWebgl2 && spec.renderer !== 'webgl2' ? await versusWebgl2() : null;
  return {
    model: spec.model,
    triangles: stats.trianglesIn,
    mode: spec.mode,
    renderer: spec.renderer,
    threads: drawnOn,
    medianMs: timing.medianMs,
    p95Ms: timing.p95Ms,
    fps: timing.fps,
    stages: timing.stages,
    error: measured && {
      coverage: measured.coverage,
      maxDiff: measured.maxDiff,
      meanDiff: measured.meanDiff,
      psnr: measured.psnr,
    },
    heapBytes: stats.heapBytes,
    depthOrder: measured && measured.depthOrder >= 0 ? measured.depthOrder : null, // -1: the renderer cannot say
    versusWebgl2: versus,
    streams: stats.streams,
    streamBytes: stats.streamBytes,
    trianglesDrawn: stats.trianglesDrawn,
    frames: timing.frames,
    renderMs: timing.renderMs,
    ...(spec.tessellation ? { tessellation: spec.tessellation } : {}),
  };
}
