// One row of the benchmark, measured in the page through window.easel: the frame
// rate of one model in one mode with one renderer, its error against the exact
// reference and against the WebGL2 picture of the same scene, and its memory.
//
// Self-contained on purpose: Node hands it to the page as source
// (page.evaluate(measureRow, spec)) and the Benchmarks view calls it directly, so it
// uses nothing but window.easel and what it defines inside itself.

/**
 * @param {import('./measure').RowSpec} spec
 * @returns {Promise<import('./measure').Row>}
 */
export async function measureRow(spec) {
  const easel = window.easel;

  // The error of one picture against another, with the definitions of the
  // reference's (wasm/src/reference/error.cpp): a pixel is covered when it is not
  // the background colour, and `coverage` is the share of pixels covered in exactly
  // one of the two; the colour figures are over r, g and b of every pixel.
  function pictureError(a, b, background) {
    const [r, g, bl] = background;
    let coverageDiffers = 0, worst = 0, sum = 0, sumSquares = 0;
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

  const raster = spec.renderer.replace(/^easel:/, '');
  const options = {
    width: spec.width,
    height: spec.height,
    shading: spec.mode,
    raster,
    zbuffer: true,
    cull: true,
    debug: 'none',
    background: spec.background,
  };

  // The WebGL2 picture of the same frame, compared with this renderer's.
  async function versusWebgl2() {
    const mine = await easel.pixels();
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
  // A short run first, to pick a frame count that fills the time budget.
  const probe = await easel.bench(spec.probeFrames);
  const frames = Math.round(Math.min(spec.maxFrames, Math.max(spec.minFrames, spec.budgetMs / Math.max(probe.medianMs, 0.01))));
  const timing = await easel.bench(frames);
  const stats = easel.stats();
  const measured = spec.error && spec.mode !== 'wireframe' ? await easel.error() : null;
  const versus = spec.versusWebgl2 && raster !== 'webgl2' ? await versusWebgl2() : null;
  return {
    model: spec.model,
    triangles: stats.trianglesIn,
    mode: spec.mode,
    renderer: spec.renderer,
    medianMs: timing.medianMs,
    p95Ms: timing.p95Ms,
    fps: timing.fps,
    stages: timing.stages,
    error: measured && { coverage: measured.coverage, maxDiff: measured.maxDiff, meanDiff: measured.meanDiff, psnr: measured.psnr },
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
