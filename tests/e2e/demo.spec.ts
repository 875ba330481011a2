// The demo page end to end: the render thread draws, the drawing thread presents,
// the controls and window.easel change the picture, on both ways a frame reaches the
// page (shared memory when cross-origin isolated, transfer on a plain static host).
import type { Page } from '@playwright/test';
import { expect, openEasel, test } from './fixtures';
import { labFolders } from '../labs/submissions';

// The clear colour the tests ask for, so "background" means something exact.
const BACKGROUND = [32, 36, 42];

interface Picture {
  width: number;
  height: number;
  /** Pixels that are not the background colour. */
  covered: number;
  center: number[];
  corners: number[][];
  /** A cheap fingerprint of the whole picture. */
  hash: number;
}

/** Waits for a frame showing every change made so far, and sums it up in the page. */
async function picture(page: Page): Promise<Picture> {
  return page.evaluate(async (bg) => {
    const { width, height, rgba } = await window.easel.pixels();
    const at = (x: number, y: number) => {
      const i = 4 * (y * width + x);
      return [rgba[i], rgba[i + 1], rgba[i + 2]];
    };
    let covered = 0;
    let hash = 0;
    for (let i = 0; i < rgba.length; i += 4) {
      if (rgba[i] !== bg[0] || rgba[i + 1] !== bg[1] || rgba[i + 2] !== bg[2]) covered++;
      hash = (Math.imul(hash, 31) + rgba[i] + (rgba[i + 1] << 8) + (rgba[i + 2] << 16)) | 0;
    }
    return {
      width,
      height,
      covered,
      center: at(width >> 1, height >> 1),
      corners: [at(0, 0), at(width - 1, 0), at(0, height - 1), at(width - 1, height - 1)],
      hash,
    };
  }, BACKGROUND);
}

async function start(page: Page, url = '/'): Promise<void> {
  await openEasel(page, url);
  await page.evaluate((bg) => window.easel.set({ background: bg }), BACKGROUND);
}

async function expectSilhouette(page: Page): Promise<void> {
  const p = await picture(page);
  expect(p.covered).toBeGreaterThan(0.02 * p.width * p.height);
  expect(p.center).not.toEqual(BACKGROUND);
  for (const corner of p.corners) expect(corner).toEqual(BACKGROUND);
}

test('the demo starts, cross-origin isolated, with frames in shared memory', async ({ page, pageErrors }) => {
  await start(page);
  const state = await page.evaluate(() => ({
    isolated: self.crossOriginIsolated,
    models: window.easel.models(),
    rasters: window.easel.variants('raster'),
    stats: window.easel.stats(),
  }));
  expect(state.isolated).toBe(true);
  expect(state.stats.path).toBe('shared');
  for (const name of ['tetrahedron', 'cube', 'cylinder', 'cone', 'sphere', 'torus', 'teapot']) {
    expect(state.models).toContain(name);
  }
  expect(state.rasters).toEqual(expect.arrayContaining(['dda', 'halfspace', 'canvas2d']));
  await expect(page.locator('canvas#view')).toBeVisible();
  await expect(page.locator('#frame-bar')).toContainText('fps');
  expect(pageErrors).toEqual([]);
});

test('the bunny renders: a silhouette in the middle, background in the corners', async ({ page, pageErrors }) => {
  await start(page);
  const loaded = await page.evaluate(() => window.easel.load('bunny'));
  expect(loaded.triangles).toBeGreaterThan(60_000);
  await expectSilhouette(page);
  const stats = await page.evaluate(() => window.easel.stats());
  expect(stats.trianglesIn).toBe(loaded.triangles);
  expect(stats.trianglesDrawn).toBeGreaterThan(0);
  expect(stats.trianglesDrawn).toBeLessThanOrEqual(stats.trianglesIn);
  expect(pageErrors).toEqual([]);
});

test('every shading mode and every raster variant draws something', async ({ page, pageErrors }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  const results = await page.evaluate(async () => {
    const e = window.easel;
    const runs: Array<{ shading: string; raster: string }> = [];
    for (const shading of ['wireframe', 'flat', 'gouraud', 'phong', 'textured', 'bump'] as const) {
      runs.push({ shading, raster: 'halfspace' });
    }
    for (const raster of e.variants('raster')) runs.push({ shading: 'gouraud', raster });
    return runs;
  });
  const seen = new Set<number>();
  for (const run of results) {
    await page.evaluate((o) => window.easel.set(o as any), run);
    const p = await picture(page);
    expect(p.covered, `${run.shading} / ${run.raster}`).toBeGreaterThan(0.01 * p.width * p.height);
    expect(p.center, `${run.shading} / ${run.raster}`).not.toEqual(BACKGROUND);
    seen.add(p.hash);
  }
  // The modes draw different pictures, not one picture six times.
  expect(seen.size).toBeGreaterThanOrEqual(6);
  expect(pageErrors).toEqual([]);
});

test('debug views draw, and overdraw counts fragments', async ({ page }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  for (const debug of ['overdraw', 'depth', 'normals', 'triangles'] as const) {
    await page.evaluate((d) => window.easel.set({ debug: d }), debug);
    const p = await picture(page);
    expect(p.covered, debug).toBeGreaterThan(0.01 * p.width * p.height);
  }
  await page.evaluate(() => window.easel.set({ debug: 'overdraw' }));
  const counts = await page.evaluate(async () => {
    const o = await window.easel.overdraw();
    let covered = 0;
    for (const c of o.counts) if (c > 0) covered++;
    return { width: o.width, height: o.height, length: o.counts.length, covered };
  });
  expect(counts.length).toBe(counts.width * counts.height);
  expect(counts.covered).toBeGreaterThan(0);
});

test('dragging on the canvas turns the camera', async ({ page }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  const before = await picture(page);
  const box = (await page.locator('canvas#view').boundingBox())!;
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y + 10, { steps: 6 });
  await page.mouse.move(x + 120, y + 20, { steps: 6 });
  await page.mouse.up();
  await page.waitForTimeout(100); // the camera is sent on the next animation frame
  const after = await picture(page);
  expect(after.hash).not.toBe(before.hash);
  expect(after.covered).toBeGreaterThan(0);
});

test('a bad OBJ file shows its error, and the previous model keeps rendering', async ({ page }) => {
  await start(page);
  const teapot = await page.evaluate(() => window.easel.load('teapot'));
  await page.locator('input#file').setInputFiles({
    name: 'broken.obj',
    mimeType: 'text/plain',
    buffer: Buffer.from('# a triangle that points past its vertices\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n'),
  });
  const box = page.locator('#error');
  await expect(box).toBeVisible();
  await expect(box).toContainText('broken.obj');
  await expect(box).toContainText(/line 5/);
  await expectSilhouette(page);
  const stats = await page.evaluate(() => window.easel.stats());
  expect(stats.trianglesIn).toBe(teapot.triangles);
  const before = stats.presentedFrames;
  await expect.poll(() => page.evaluate(() => window.easel.stats().presentedFrames)).toBeGreaterThan(before);
});

test('a generated shape loads at another tessellation; a model file takes none', async ({ page }) => {
  await openEasel(page);
  // Newell's 32 patches at n x n quads, less the 8n zero-area triangles at the poles.
  for (const n of [3, 12])
    expect(await page.evaluate((n) => window.easel.load('teapot', { tessellation: n }), n)).toMatchObject({
      triangles: 64 * n * n - 8 * n,
    });
  for (const [name, tessellation, message] of [
    ['teapot', 0, /whole number from 1 to 256, not 0/],
    ['sphere', 2.5, /whole number from 1 to 256, not 2.5/],
    ['bunny', 8, /'bunny' is a model file; only the generated shapes/],
  ] as const) {
    const error = await page.evaluate(
      ([m, t]) =>
        window.easel.load(m, { tessellation: t }).then(
          () => 'loaded',
          (e) => e.message,
        ),
      [name, tessellation] as const,
    );
    expect(error).toMatch(message);
  }
});

test('errors from window.easel say what was wrong', async ({ page }) => {
  await start(page);
  const messages = await page.evaluate(async () => {
    const e = window.easel;
    const out: string[] = [];
    await e.load('no-such-model').catch((error: Error) => out.push(error.message));
    await e
      .loadMesh({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array([0, 1, 3]) })
      .catch((error: Error) => out.push(error.message));
    try {
      e.set({ shading: 'glossy' as any });
    } catch (error) {
      out.push((error as Error).message);
    }
    return out;
  });
  expect(messages).toHaveLength(3);
  expect(messages[0]).toContain('no-such-model');
  expect(messages[0]).toContain('teapot'); // the valid names are listed
  expect(messages[1]).toMatch(/indices|vertex|vertices/);
  expect(messages[2]).toContain('glossy');
});

test('material and lights from window.easel light the picture; bad ones are named at once', async ({
  page,
  pageErrors,
}) => {
  await start(page);
  await page.evaluate(() => window.easel.load('sphere'));
  // Red, lit by ambient only: the centre is the albedo times the ambient weight.
  await page.evaluate(() =>
    window.easel.set({
      shading: 'flat',
      material: { albedo: [1, 0, 0], ambient: 1, diffuse: 0, specular: 0 },
      lights: [],
    }),
  );
  const red = await picture(page);
  expect(red.center).toEqual([255, 0, 0]);
  // A white light from the eye's side adds diffuse light to the same red.
  await page.evaluate(() =>
    window.easel.set({
      material: { albedo: [1, 0, 0], ambient: 0.2, diffuse: 0.8, specular: 0 },
      lights: [
        { kind: 'directional', direction: [0, 0.3, 1] },
        { kind: 'point', position: [0, 5, 5], color: [0.2, 0.2, 0.2] },
      ],
    }),
  );
  const lit = await picture(page);
  expect(lit.center[0]).toBeGreaterThan(100);
  expect(lit.center[1]).toBe(0);
  expect(lit.hash).not.toBe(red.hash);

  const messages = await page.evaluate(() => {
    const attempts: unknown[] = [
      { lights: [{ kind: 'spot', position: [0, 0, 1] }] },
      { lights: [{ kind: 'point', direction: [0, 0, 1] }] },
      { material: { albedo: [1, 1] } },
      { material: { gloss: 3 } },
      { camera: { eye: [0, 0, 1], target: [0, 0, 0], zoom: 2 } },
      { camera: { eye: [0, NaN, 1], target: [0, 0, 0] } },
      { camera: { eye: [0, 0, 1], target: [0, 0, 0], near: 5, far: 1 } },
      { texture: { filter: 'trilinear' } },
      { sheen: true },
    ];
    return attempts.map((o) => {
      try {
        window.easel.set(o as never);
        return 'no error';
      } catch (error) {
        return (error as Error).message;
      }
    });
  });
  expect(messages[0]).toMatch(/^set: lights\[0\]\.kind: 'spot' is not one of directional, point$/);
  expect(messages[1]).toContain("lights[0]: unknown option 'direction'");
  expect(messages[1]).toContain('kind, position, color');
  expect(messages[2]).toContain('material.albedo: [1, 1]');
  expect(messages[3]).toContain("'gloss'");
  expect(messages[3]).toContain('albedo, ambient, diffuse, specular, shininess');
  expect(messages[4]).toContain("'zoom'");
  expect(messages[4]).toContain('fovY');
  expect(messages[5]).toMatch(/camera\.eye: \[0, NaN, 1\] is not three finite numbers/);
  expect(messages[6]).toContain('0 < near < far');
  expect(messages[7]).toContain("texture.filter: 'trilinear' is not one of nearest, bilinear");
  expect(messages[8]).toContain("unknown option 'sheen'");
  expect(messages[8]).toContain('material, lights');

  // A value of the right shape that the C API refuses: set() returns, the error
  // box says why, and the picture stays as it was.
  await page.evaluate(() => window.easel.set({ material: { albedo: [2, 0, 0] } }));
  await expect(page.locator('#error')).toContainText('albedo must be three numbers from 0 to 1');
  expect((await picture(page)).hash).toBe(lit.hash);
  expect(pageErrors).toEqual([]);
});

test('each frame is presented once, and frames keep coming', async ({ page }) => {
  await start(page);
  const samples = await page.evaluate(async () => {
    const out: Array<{ presented: number; rendered: number }> = [];
    for (let i = 0; i < 10; i++) {
      await new Promise((r) => setTimeout(r, 100));
      const s = window.easel.stats();
      out.push({ presented: s.presentedFrames, rendered: s.renderedFrames });
    }
    return out;
  });
  for (const s of samples) {
    expect(s.presented).toBeLessThanOrEqual(s.rendered);
    // Two colour buffers: at most two frames rendered and not yet presented.
    expect(s.rendered - s.presented).toBeLessThanOrEqual(2);
  }
  expect(samples[samples.length - 1].presented).toBeGreaterThan(samples[0].presented);
});

test('bench times back-to-back frames, presenting included, with every row of the profile', async ({ page }) => {
  await start(page);
  await page.evaluate(() => window.easel.load('teapot'));
  const r = await page.evaluate(() => window.easel.bench(30));
  expect(r.medianMs).toBeGreaterThan(0);
  expect(r.p95Ms).toBeGreaterThanOrEqual(r.medianMs);
  expect(r.fps).toBeCloseTo(1000 / r.medianMs, 6);
  const rows = ['setup', 'clear', 'object', 'world', 'view', 'screen', 'raster', 'hand-off', 'present'];
  expect(Object.keys(r.stages)).toEqual(rows);
  for (const row of rows) expect(r.stages[row], row).toBeGreaterThanOrEqual(0);
});

test('dist/ on a static host without COOP/COEP: frames by transfer, the bunny renders', async ({
  page,
  staticURL,
  pageErrors,
}) => {
  await start(page, `${staticURL}/`);
  const state = await page.evaluate(() => ({ isolated: self.crossOriginIsolated, path: window.easel.stats().path }));
  expect(state.isolated).toBe(false);
  expect(state.path).toBe('transfer');
  // Service workers are off here, so the site's could not isolate the page: it says why.
  await expect(page.locator('#path')).toHaveText('Frames by transfer · page not isolated');
  await expect(page.locator('#path')).toHaveAttribute(
    'title',
    /not isolated: the service worker did not start \(registration was refused\)/,
  );
  await page.evaluate(() => window.easel.load('bunny'));
  await expectSilhouette(page);
  const s = await page.evaluate(() => window.easel.stats());
  expect(s.presentedFrames).toBeGreaterThan(0);
  expect(s.presentedFrames).toBeLessThanOrEqual(s.renderedFrames);
  expect(pageErrors).toEqual([]);
});

test('the demo leads to the labs', async ({ page }) => {
  await openEasel(page);
  await page.getByRole('link', { name: /The labs/ }).click();
  await expect(page).toHaveURL(/labs\.html$/);
  await expect(page.locator('.lab-card')).toHaveCount(labFolders().length);
});
