// The WebGL2 baseline as an application writes it (webgl2-app: static buffers,
// transforms and Gouraud lighting in the vertex shader, one drawElements per
// object, a frame closed by a one-pixel readPixels), end to end in Chromium
// (SwiftShader, headless): it draws the scene the pipeline shows, from the same
// camera, close to the exact reference, and uploads its model once per geometry,
// never per frame. Every bufferData of the page's own WebGL2 contexts is counted
// (the render thread's are in a worker, out of sight here, as they should be).
import type { Page } from '@playwright/test';
import { measureRow, type RowSpec } from '../../web/src/ui/benchmarks/measure.js';
import { BACKGROUND } from '../../web/src/ui/benchmarks/plan.js';
import { expect, openEasel, test } from './fixtures';

const SCENE = {
  width: 320,
  height: 240,
  shading: 'gouraud',
  zbuffer: true,
  cull: true,
  background: BACKGROUND,
} as const;

/** Shows `model` in the pipeline (exact raster) and in the baseline, from the page's camera. */
async function show(page: Page, model: string) {
  await page.evaluate(
    async ({ model, scene }) => {
      const easel = window.easel;
      await easel.load(model);
      const options = { ...scene, raster: 'halfspace', debug: 'none' } as const;
      easel.set(options);
      await easel.frame();
      await window.easelBaselines!['webgl2-app'].show({ model, options, camera: easel.camera() });
    },
    { model, scene: SCENE },
  );
}

const uploads = (page: Page) => page.evaluate(() => (window as unknown as { uploads: number }).uploads);

test.describe('the webgl2-app baseline', () => {
  test.beforeEach(async ({ page }) => {
    await page.addInitScript(() => {
      const w = window as unknown as { uploads: number };
      w.uploads = 0;
      const bufferData = WebGL2RenderingContext.prototype.bufferData as (...args: unknown[]) => void;
      WebGL2RenderingContext.prototype.bufferData = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        w.uploads++;
        return bufferData.apply(this, args);
      } as typeof WebGL2RenderingContext.prototype.bufferData;
    });
    await openEasel(page);
  });

  test('draws the pipeline’s scene close to the exact reference and to the pipeline’s own picture', async ({
    page,
    pageErrors,
  }) => {
    await show(page, 'teapot');
    const figures = await page.evaluate(async () => {
      const app = window.easelBaselines!['webgl2-app'];
      await app.bench(3);
      const error = await app.error();
      // Against the pipeline's exact picture of the same frame: the same camera, or
      // the silhouettes would part.
      const mine = (await app.pixels()).rgba;
      const ours = (await window.easel.pixels()).rgba;
      const [r, g, b] = [32, 36, 42];
      let covered = 0,
        differs = 0,
        worst = 0;
      for (let i = 0; i < mine.length; i += 4) {
        const a = mine[i] !== r || mine[i + 1] !== g || mine[i + 2] !== b;
        const o = ours[i] !== r || ours[i + 1] !== g || ours[i + 2] !== b;
        covered += +o;
        differs += +(a !== o);
        if (a && o) for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(mine[i + c] - ours[i + c]));
      }
      return { error, pixels: mine.length / 4, covered, differs, worst, stats: app.stats() };
    });
    expect(figures.stats).toMatchObject({ trianglesIn: 2256, trianglesDrawn: 2256 });
    // Same pixel rules: a handful of pixels along edges at most (of 76,800).
    expect(figures.error!.coverage).toBeLessThan(1e-3);
    expect(figures.error!.meanDiff).toBeLessThan(1);
    expect(figures.error!.psnr).toBeGreaterThan(35);
    expect(figures.covered).toBeGreaterThan(0.1 * figures.pixels); // the teapot fills the frame
    expect(figures.differs).toBeLessThan(1e-3 * figures.pixels);
    expect(figures.worst).toBeLessThan(128); // a colour off only where an edge pixel changed hands
    expect(pageErrors).toEqual([]);
  });

  test('uploads its model once per geometry, never per frame', async ({ page }) => {
    await show(page, 'teapot');
    const once = await uploads(page);
    expect(once).toBe(3); // positions, normals, indices (no model colours)
    await page.evaluate(() => window.easelBaselines!['webgl2-app'].bench(30));
    expect(await uploads(page)).toBe(once);
    // The same model from another camera: posed again, nothing uploaded.
    await page.evaluate(async () => {
      const app = window.easelBaselines!['webgl2-app'];
      const options = { width: 320, height: 240, shading: 'gouraud' as const };
      await app.show({ model: 'teapot', options, camera: { eye: [0.5, 1, 4], target: [0, 0.3, 0] } });
      await app.bench(10);
    });
    expect(await uploads(page)).toBe(once);
    await show(page, 'sphere');
    expect(await uploads(page)).toBe(2 * once);
  });

  test('is a row of the benchmark: speed beside its error, Gouraud only', async ({ page }) => {
    const spec: RowSpec = {
      model: 'teapot',
      load: true,
      mode: 'gouraud',
      renderer: 'webgl2-app',
      width: 320,
      height: 240,
      background: BACKGROUND,
      budgetMs: 0,
      minFrames: 5,
      maxFrames: 5,
      probeFrames: 2,
      error: true,
      versusWebgl2: true,
    };
    const row = await page.evaluate(measureRow, spec);
    expect(row).toMatchObject({
      model: 'teapot',
      renderer: 'webgl2-app',
      triangles: 2256,
      frames: 5,
      depthOrder: null,
    });
    expect(row.medianMs).toBeGreaterThan(0);
    expect(row.error!.coverage).toBeLessThan(1e-3);
    expect(row.versusWebgl2!.coverage).toBeLessThan(1e-3);
    const flat = page.evaluate(measureRow, { ...spec, mode: 'flat', load: false });
    await expect(flat).rejects.toThrow(/Gouraud only/);
  });
});
