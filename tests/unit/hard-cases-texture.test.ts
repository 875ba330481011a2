// Hard cases of texture coordinates (issue 4, cases 9 and 11): perspective-correct
// interpolation on a plane seen at a grazing angle, and wrapping of coordinates near
// 10^4, each against the reference renderer for both C++ raster variants. A texture
// whose texel i has the colour (i & 255, i >> 8, 0) makes u readable from the
// picture. Half-space results are asserted; the DDA's are reported in the table
// printed at the end.
import { describe, expect, it } from 'vitest';
import { core, drawScene, findings, loadView, measure, RASTERS, useHardCases } from './hard-case-kit';

useHardCases();


// ---- 9, 11: texture coordinates ------------------------------------------------

/** A 4096 x 1 texture whose texel i reads back as i = r + 256 g (nearest filtering). */
function uTexture(wrap: 'clamp' | 'repeat') {
  const rgba = new Uint8Array(4096 * 4);
  for (let i = 0; i < 4096; i++) rgba.set([i & 255, i >> 8, 0, 255], 4 * i);
  core.setTexture(rgba, 4096, 1);
  return { shading: 'textured' as const, texture: { filter: 'nearest' as const, wrap }, material: { ambient: 1, diffuse: 0, specular: 0 } };
}

/** Texel index per pixel, -1 where `covered` says no triangle is. */
function texels(rgba: Uint8ClampedArray, covered: ArrayLike<number>): Int32Array {
  return Int32Array.from(covered, (c, p) => (c ? rgba[4 * p] + 256 * rgba[4 * p + 1] : -1));
}

/** The largest and mean |difference| of two texel pictures where both have a texel. */
function texelDiff(a: Int32Array, b: Int32Array) {
  let max = 0, sum = 0, n = 0;
  for (let p = 0; p < a.length; p++)
    if (a[p] >= 0 && b[p] >= 0) (max = Math.max(max, Math.abs(a[p] - b[p]))), (sum += Math.abs(a[p] - b[p])), n++;
  return { max, mean: n ? sum / n : 0, n };
}

describe('9. a textured plane at a grazing angle (89.9 degrees)', () => {
  it('interpolates u perspective-correctly to within 2 texels of 4096 of the reference', () => {
    // The plane holds the x axis and a direction 0.1 degree below the view axis: its
    // normal is 89.9 degrees from the view direction. It runs 200 units away from its
    // near edge; u grows both away (0 to 0.5) and across it (0 to 0.5), so rows see it
    // change too. On screen it is some 60 rows, most of its depth in the last few.
    const a = (0.1 * Math.PI) / 180, L = 200, t = [0, -Math.sin(a), -Math.cos(a)], q = [0, -0.01, -1];
    const far = q.map((c, k) => c + L * t[k]);
    loadView([[-1.5, q[1], q[2]], [1.5, q[1], q[2]], [30, far[1], far[2]], [-30, far[1], far[2]]], [0, 1, 2, 0, 2, 3],
             [[0, 0.5], [0.5, 0.5], [1, 0.5], [0.5, 0.5]]);
    drawScene({ width: 320, height: 240, ...uTexture('clamp'), camera: { eye: [0, 0, 0], target: [0, 0, -1], fovY: 2, near: 0.5, far: 500 } });
    const covered = core.referenceCoverage(), reference = texels(core.referencePixels().rgba, covered);
    for (const raster of RASTERS) {
      const { rgba } = measure(raster, '9 grazing plane');
      const d = texelDiff(texels(rgba, covered), reference);
      findings.at(-1)!.notes = `u within ${d.max} texels (mean ${d.mean.toFixed(4)}) on ${d.n} px`;
      if (raster === 'halfspace') {
        expect(d.n).toBeGreaterThan(3000);
        expect(new Set(reference).size).toBeGreaterThan(1000); // u spans the texture: the test can see an error
        expect(d.max).toBeLessThanOrEqual(2);
      }
    }
  });
});

describe('11. texture coordinates near 10^4', () => {
  it('wrap without losing texel precision: the picture of u + 10^4 is that of u, and the reference', () => {
    // u from 0.125 to 0.875 (exact in float at 10^4 too, where a float's step is 2^-10,
    // four texels of 4096) on a quad seen at an angle.
    const quad = [[-2, -1.5, 0], [2, -1.5, -1], [2, 1.5, -1.5], [-2, 1.5, -0.25]];
    const pictures: Int32Array[] = [];
    for (const shift of [0, 1e4]) {
      loadView(quad, [0, 1, 2, 0, 2, 3], [[0.125 + shift, 0.5], [0.875 + shift, 0.5], [0.875 + shift, 0.5], [0.125 + shift, 0.5]]);
      drawScene({ width: 200, height: 150, ...uTexture('repeat'), camera: { eye: [0.5, 0.3, 4], target: [0, 0, -0.5] } });
      const covered = core.referenceCoverage(), reference = texels(core.referencePixels().rgba, covered);
      for (const raster of RASTERS) {
        const mine = texels(measure(raster, `11 u + ${shift}`).rgba, covered), d = texelDiff(mine, reference);
        findings.at(-1)!.notes = `u within ${d.max} texels; ${new Set(mine).size} texels seen`;
        if (raster === 'halfspace') {
          expect(d.max).toBeLessThanOrEqual(1);
          pictures.push(mine);
        }
      }
    }
    expect(texelDiff(pictures[0], pictures[1]).max).toBe(0);
    expect(new Set(pictures[1]).size).toBeGreaterThan(1000); // every texel of the range, not every fourth
  });
});
