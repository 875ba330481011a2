// A floor that runs on behind the eye, drawn at 800 x 600 on the page's `easel`: the
// near plane cuts both its triangles, and pixel (400, 480) lies on a cut one. The
// inspector's clipping test (tests/e2e/inspector.spec.ts) and its screenshot of
// clipping (inspector-screenshots.mjs) draw it.

/** @param {import('@playwright/test').Page} page */
export async function drawFloorBehindEye(page) {
  await page.evaluate(() =>
    window.easel.loadMesh({
      positions: new Float32Array([-5, 0, 10, 5, 0, 10, 5, 0, -10, -5, 0, -10]),
      indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
    }),
  );
  await page.evaluate(() =>
    window.easel.set({
      shading: 'gouraud',
      cull: false,
      width: 800,
      height: 600,
      camera: { eye: [0.4, 1, 3], target: [0, 0, -2], near: 0.5, far: 50 },
    }),
  );
  await page.evaluate(() => window.easel.frame());
}
