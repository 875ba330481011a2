// The WebGL2 baseline end to end: Chromium's own GPU path (SwiftShader, headless)
// draws the same scene with the same camera and lighting model, and its picture is
// measured against the exact reference like any variant's. It follows the same
// rules (pixel centres, no multisampling), so it must agree closely, but not
// exactly: its subpixel precision and float arithmetic are its own.
import type { Page } from '@playwright/test';
import { expect, openEasel, test } from './fixtures';

async function errorOf(page: Page, options: Record<string, unknown>) {
  return page.evaluate(async (o) => {
    window.easel.set(o as any);
    await window.easel.frame();
    return window.easel.error();
  }, options);
}

test.describe('the WebGL2 baseline', () => {
  test.beforeEach(async ({ page }) => {
    await openEasel(page);
    await page.evaluate(() => window.easel.load('teapot'));
  });

  test('is a raster variant, and draws every shading close to the exact reference', async ({ page, pageErrors }) => {
    expect(await page.evaluate(() => window.easel.variants('raster'))).toContain('webgl2');
    for (const shading of ['flat', 'gouraud', 'phong', 'textured']) {
      const gl = await errorOf(page, { width: 320, height: 240, shading, raster: 'webgl2', zbuffer: true, cull: true });
      const ours = await errorOf(page, { raster: 'halfspace' });
      expect(gl, shading).not.toBeNull();
      // Same coverage rules: a handful of pixels along edges at most (of 76,800).
      expect(gl!.coverage, shading).toBeLessThan(1e-3);
      expect(gl!.meanDiff, shading).toBeLessThan(1);
      expect(gl!.psnr, shading).toBeGreaterThan(35);
      expect(gl!.depthOrder, shading).toBeLessThan(40);
      // ...while the half-space rasterizer is exact in coverage on the same frame.
      expect(ours!.coverage, shading).toBe(0);
    }
    expect(pageErrors).toEqual([]);
  });

  test('counts every triangle as handed to the GPU, and has no reference in wireframe', async ({ page }) => {
    const stats = await page.evaluate(async () => {
      window.easel.set({ raster: 'webgl2', shading: 'gouraud' });
      await window.easel.frame();
      return window.easel.stats();
    });
    expect(stats.trianglesIn).toBe(2256);
    expect(stats.trianglesDrawn).toBe(2256);
    expect(await errorOf(page, { shading: 'wireframe' })).toBeNull();
    const lines = await page.evaluate(async () => {
      const { rgba } = await window.easel.pixels();
      let light = 0;
      for (let i = 0; i < rgba.length; i += 4) light += +(rgba[i] > 200 && rgba[i + 1] > 200);
      return light;
    });
    expect(lines).toBeGreaterThan(2000); // the teapot's edges in the wireframe's light grey
  });

  test('counts fragments in the overdraw view: a fan of 200 triangles covers each pixel once', async ({ page }) => {
    const counts = await page.evaluate(async () => {
      // A fan in an orthographic camera of 1 unit a pixel, its centre off the pixel grid
      // (a loaded mesh is centred on the origin).
      const n = 200,
        positions = [31.37, 30.81, 0],
        indices: number[] = [];
      for (let k = 0; k < n; k++)
        positions.push(
          31.37 + 27.3 * Math.cos((2 * Math.PI * k) / n),
          30.81 + 27.3 * Math.sin((2 * Math.PI * k) / n),
          0,
        );
      for (let k = 0; k < n; k++) indices.push(0, 1 + k, 1 + ((k + 1) % n));
      await window.easel.loadMesh({ positions: new Float32Array(positions), indices: new Uint32Array(indices) });
      window.easel.set({
        width: 64,
        height: 64,
        raster: 'webgl2',
        shading: 'flat',
        debug: 'overdraw',
        cull: false,
        camera: {
          eye: [0.37, -0.19, 10],
          target: [0.37, -0.19, 0],
          projection: 'orthographic',
          orthoHeight: 64,
          near: 1,
          far: 20,
        } as any,
      });
      await window.easel.frame();
      const { counts } = await window.easel.overdraw();
      const histogram = [0, 0, 0];
      for (const c of counts) histogram[Math.min(c, 2)]++;
      return histogram;
    });
    expect(counts[1]).toBeGreaterThan(2200); // about pi * 27.3^2 = 2,341 pixels
    expect(counts[2]).toBe(0); // no double hits along the 200 shared edges
    // A closed sphere without culling: front and back, two fragments a pixel.
    const layers = await page.evaluate(async () => {
      await window.easel.load('sphere');
      window.easel.set({
        width: 160,
        height: 120,
        raster: 'webgl2',
        debug: 'overdraw',
        cull: false,
        camera: { eye: [0.1, 0.2, 3.1], target: [0, 0, 0] },
      });
      await window.easel.frame();
      const { counts } = await window.easel.overdraw();
      return [...new Set(counts)].sort();
    });
    expect(layers).toEqual([0, 2]);
  });

  test('draws on a static host too, where frames travel by transfer', async ({ page, staticURL }) => {
    await openEasel(page, `${staticURL}/`);
    await page.evaluate(() => window.easel.load('teapot'));
    const gl = await errorOf(page, { width: 320, height: 240, shading: 'phong', raster: 'webgl2' });
    expect(gl!.coverage).toBeLessThan(1e-3);
    expect(await page.evaluate(() => window.easel.stats().path)).toBe('transfer');
  });
});
