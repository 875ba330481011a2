// Hard cases of texture coordinates (cases 9 and 11; docs/design.md, Correctness and error): perspective-correct
// interpolation on a plane seen at a grazing angle, and wrapping of coordinates near
// 10^4, each against the reference renderer for both C++ raster variants. A texture
// whose texel i has the colour (i & 255, i >> 8, 0) makes u readable from the
// picture. Every variant is judged and reported in the table printed at the end;
// the half-space one must keep the invariants.
import { describe, expect, it } from 'vitest';
import { grazingPlane, shiftedQuad } from '../../web/src/labs/hard-case-scenes.js';
import { core, eachRaster, errorFigures, measure, type Measured, show, useHardCases } from './hard-case-kit';

useHardCases('texture');

// ---- 9, 11: texture coordinates ------------------------------------------------

/** A 4096 x 1 texture whose texel i reads back as i = r + 256 g (nearest filtering). */
function uTexture(wrap: 'clamp' | 'repeat') {
  const rgba = new Uint8Array(4096 * 4);
  for (let i = 0; i < 4096; i++) rgba.set([i & 255, i >> 8, 0, 255], 4 * i);
  core.setTexture(rgba, 4096, 1);
  return {
    shading: 'textured' as const,
    texture: { filter: 'nearest' as const, wrap },
    material: { ambient: 1, diffuse: 0, specular: 0 },
  };
}

/** Texel index per pixel, -1 where `covered` says no triangle is. */
function texels(rgba: Uint8ClampedArray, covered: ArrayLike<number>): Int32Array {
  return Int32Array.from(covered, (c, p) => (c ? rgba[4 * p] + 256 * rgba[4 * p + 1] : -1));
}

/** The largest and mean |difference| of two texel pictures where both have a texel. */
function texelDiff(a: Int32Array, b: Int32Array) {
  let max = 0,
    sum = 0,
    n = 0;
  for (let p = 0; p < a.length; p++)
    if (a[p] >= 0 && b[p] >= 0) (max = Math.max(max, Math.abs(a[p] - b[p]))), (sum += Math.abs(a[p] - b[p])), n++;
  return { max, mean: n ? sum / n : 0, n };
}

describe('9. a textured plane at a grazing angle (89.9 degrees)', () => {
  it('interpolates u perspective-correctly to within 2 texels of 4096 of the reference', () => {
    show(grazingPlane(), uTexture('clamp'));
    const covered = core.referenceCoverage(),
      reference = texels(core.referencePixels().rgba, covered);
    expect(new Set(reference).size).toBeGreaterThan(1000); // u spans the texture: the test can see an error
    const diff = (m: Measured) => texelDiff(texels(m.rgba, covered), reference);
    eachRaster(
      '9 grazing plane',
      'u perspective-correct: within 2 texels of 4096 of the reference',
      measure,
      (m) => {
        const d = diff(m);
        return { ...errorFigures(m.error), texels: d.max, meanTexels: Number(d.mean.toFixed(4)), pixels: d.n };
      },
      (m) => {
        const d = diff(m);
        expect(d.n).toBeGreaterThan(3000);
        expect(d.max).toBeLessThanOrEqual(2);
      },
    );
  });
});

describe('11. texture coordinates near 10^4', () => {
  it('wrap without losing texel precision: the picture of u + 10^4 is that of u, and the reference', () => {
    const pictures: Int32Array[] = [];
    for (const shift of [0, 1e4]) {
      show(shiftedQuad(shift), uTexture('repeat'));
      const covered = core.referenceCoverage(),
        reference = texels(core.referencePixels().rgba, covered);
      const [halfspace] = eachRaster(
        `11 u + ${shift}`,
        'u wraps without losing precision: within 1 texel of the reference',
        (raster) => {
          const m = measure(raster);
          return { ...m, texels: texels(m.rgba, covered) };
        },
        (m) => ({ ...errorFigures(m.error), texels: texelDiff(m.texels, reference).max, seen: new Set(m.texels).size }),
        (m) => expect(texelDiff(m.texels, reference).max).toBeLessThanOrEqual(1),
      );
      pictures.push(halfspace.texels);
    }
    expect(texelDiff(pictures[0], pictures[1]).max).toBe(0);
    expect(new Set(pictures[1]).size).toBeGreaterThan(1000); // every texel of the range, not every fourth
  });
});
