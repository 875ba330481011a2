// The reference renderer checked on cases small enough to work out by hand:
// which pixel centres a triangle covers, the top-left rule on edges through
// centres, shared edges, clipping at the near plane, and perspective-correct
// interpolation at one pixel. Then that it stays usable on the bunny.
import { beforeAll, describe, expect, it } from 'vitest';
import { EaselCore } from '../../web/src/engine/core';
import { loadModule } from './module';
import { modelBytes } from './model-files';
import { triangleColor } from './raster-scene';

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

// A 16 x 16 target seen through an orthographic camera that maps world units to
// pixels: screen (sx, sy), y down, is world (sx, 16 - sy).
const N = 16;
const ORTHO = {
  eye: [8, 8, 10],
  target: [8, 8, 0],
  up: [0, 1, 0],
  projection: 'orthographic' as const,
  orthoHeight: N,
  near: 1,
  far: 20,
};

function screenMesh(points: number[][], indices: number[]) {
  core.set({ width: N, height: N, shading: 'flat', cull: false, debug: 'none', zbuffer: true, camera: ORTHO });
  core.loadMesh({
    positions: new Float32Array(points.flatMap(([x, y, z = 0]) => [x, N - y, z])),
    indices: new Uint32Array(indices),
  });
  core.setObjectTransform(0, { translate: [0, 0, 0] });
  core.referenceRender();
  return core.referenceCoverage();
}

/** Coverage as rows of '.' (0), '#' (1), '2'... */
function picture(counts: Uint16Array): string[] {
  const rows: string[] = [];
  for (let y = 0; y < N; y++)
    rows.push(
      Array.from(counts.slice(y * N, (y + 1) * N), (c) => (c === 0 ? '.' : c === 1 ? '#' : String(c))).join(''),
    );
  return rows;
}

/** Rows of a picture where pixel (x, y) is '#' when keep(x, y). */
function rows(keep: (x: number, y: number) => boolean): string[] {
  return Array.from({ length: N }, (_, y) => Array.from({ length: N }, (_, x) => (keep(x, y) ? '#' : '.')).join(''));
}

describe('reference coverage, by hand', () => {
  it('covers the centres inside one triangle and no others', () => {
    // Legs along x = 1 and y = 1, hypotenuse x + y = 7.25; no centre on an edge.
    // Centre (x + 0.5, y + 0.5) is inside when x >= 1, y >= 1 and x + y + 1 < 7.25.
    const counts = screenMesh(
      [
        [1, 1],
        [6.25, 1],
        [1, 6.25],
      ],
      [0, 1, 2],
    );
    expect(picture(counts).slice(0, 8)).toEqual([
      '................',
      '.#####..........',
      '.####...........',
      '.###............',
      '.##.............',
      '.#..............',
      '................',
      '................',
    ]);
    expect(counts.reduce((a, c) => a + c, 0)).toBe(15);
  });

  it('takes centres on top and left edges, leaves those on bottom and right edges', () => {
    // Top edge y = 2.5, left edge x = 2.5 and a bottom-right hypotenuse x + y = 11,
    // all through centres: x >= 2, y >= 2 and x + y + 1 < 11.
    const upper = screenMesh(
      [
        [2.5, 2.5],
        [8.5, 2.5],
        [2.5, 8.5],
      ],
      [0, 1, 2],
    );
    expect(picture(upper)).toEqual(rows((x, y) => x >= 2 && y >= 2 && x + y <= 9));
    // Its mirror: bottom edge y = 8.5 and right edge x = 8.5 out, the hypotenuse
    // (now its top-left edge) in: x <= 7, y <= 7, x + y + 1 >= 11.
    const lower = screenMesh(
      [
        [8.5, 8.5],
        [2.5, 8.5],
        [8.5, 2.5],
      ],
      [0, 1, 2],
    );
    expect(picture(lower)).toEqual(rows((x, y) => x <= 7 && y <= 7 && x + y >= 10));
    // The vertex (2.5, 2.5) is on a top and a left edge: in; (8.5, 2.5) on the hypotenuse: out.
    expect(upper[2 * N + 2]).toBe(1);
    expect(upper[2 * N + 8]).toBe(0);
  });

  it('gives each centre of a shared edge to exactly one of the two triangles', () => {
    // Both halves of the square [2.5, 8.5]^2 at once, in every winding: the 6 x 6 block.
    const square = [
      [2.5, 2.5],
      [8.5, 2.5],
      [8.5, 8.5],
      [2.5, 8.5],
    ];
    for (const indices of [
      [0, 1, 3, 2, 3, 1],
      [0, 3, 1, 2, 1, 3],
      [0, 1, 2, 0, 2, 3],
      [0, 2, 1, 0, 3, 2],
    ])
      expect(picture(screenMesh(square, indices)), indices.join()).toEqual(
        rows((x, y) => x >= 2 && x <= 7 && y >= 2 && y <= 7),
      );
    // A slanted quad whose diagonal (1.5, 1.5) -> (13.5, 10.5) runs through the centres
    // (1.5 + 4k, 1.5 + 3k); its outer edges pass through none. Inside: the convex quad.
    const quad = [
      [1.5, 1.5],
      [12.25, 2.125],
      [13.5, 10.5],
      [3.125, 13.75],
    ];
    const inQuad = (x: number, y: number) =>
      [0, 1, 2, 3].every((i) => {
        const [ax, ay] = quad[i],
          [bx, by] = quad[(i + 1) % 4];
        return (bx - ax) * (y + 0.5 - ay) - (by - ay) * (x + 0.5 - ax) > 0;
      });
    for (const indices of [
      [0, 1, 2, 0, 2, 3],
      [0, 2, 1, 0, 3, 2],
      [2, 0, 1, 3, 0, 2],
    ]) {
      const counts = screenMesh(quad, indices);
      expect(Math.max(...counts)).toBe(1);
      expect(picture(counts), indices.join()).toEqual(rows(inQuad));
    }
  });
});

describe('reference clipping and interpolation', () => {
  // A perspective camera at the origin looking down -z with fovY 90: a view-space
  // point (x, y, z) lands at screen (8 + 8 x / -z, 8 - 8 y / -z) on the 16 x 16 target.
  const near = 0.5,
    far = 20;
  const PERSP = { eye: [0, 0, 0], target: [0, 0, -1], up: [0, 1, 0], fovY: 90, near, far };
  const toScreen = ([x, y, z]: number[]) => [8 + (8 * x) / -z, 8 - (8 * y) / -z];

  function viewMesh(points: number[][], indices: number[], uvs?: number[][]) {
    core.set({
      width: N,
      height: N,
      shading: uvs ? 'textured' : 'flat',
      cull: false,
      debug: 'none',
      zbuffer: true,
      camera: PERSP,
    });
    core.loadMesh({
      positions: new Float32Array(points.flat()),
      indices: new Uint32Array(indices),
      uvs: uvs && new Float32Array(uvs.flat()),
    });
    core.setObjectTransform(0, { translate: [0, 0, 0] });
    core.referenceRender();
  }

  it('draws a triangle crossing the near plane as its clipped polygon', () => {
    // One vertex behind the eye: the triangle meets z = -near along a segment.
    const P = [
      [-3, -3, -4],
      [3, -3, -4],
      [0.2, 3, 1],
    ];
    viewMesh(P, [0, 1, 2]);
    // The polygon of the triangle with z <= -near, worked out here in double.
    const poly: number[][] = [];
    for (let i = 0; i < 3; i++) {
      const a = P[i],
        b = P[(i + 1) % 3],
        da = -a[2] - near,
        db = -b[2] - near;
      if (da >= 0) poly.push(a);
      if (da >= 0 !== db >= 0) poly.push(a.map((c, k) => c + (da / (da - db)) * (b[k] - c)));
    }
    expect(poly.length).toBe(4);
    // Snapped to 1/256 pixel; covered when the centre nudged by (d, d^2) is strictly inside.
    const S = poly.map((p) => toScreen(p).map((c) => Math.round(c * 256)));
    const s = Math.sign((S[1][0] - S[0][0]) * (S[2][1] - S[0][1]) - (S[1][1] - S[0][1]) * (S[2][0] - S[0][0]));
    const inPoly = (x: number, y: number) =>
      S.every(([ax, ay], i) => {
        const [bx, by] = S[(i + 1) % S.length],
          dx = s * (bx - ax),
          dy = s * (by - ay);
        const e = dx * (256 * y + 128 - ay) - dy * (256 * x + 128 - ax);
        return e > 0 || (e === 0 && (dy < 0 || (dy === 0 && dx > 0)));
      });
    expect(picture(core.referenceCoverage())).toEqual(rows(inPoly));
    expect(core.referenceCoverage().reduce((a, c) => a + c, 0)).toBeGreaterThan(100);
    // At a centre, the window depth of the ray's hit on the triangle's plane.
    const n = [0, 1, 2].map(
      (k) =>
        (P[1][(k + 1) % 3] - P[0][(k + 1) % 3]) * (P[2][(k + 2) % 3] - P[0][(k + 2) % 3]) -
        (P[1][(k + 2) % 3] - P[0][(k + 2) % 3]) * (P[2][(k + 1) % 3] - P[0][(k + 1) % 3]),
    );
    const d = [(8.5 - 8) / 8, (8 - 10.5) / 8, -1]; // the ray through the centre of pixel (8, 10)
    const zv = -(n[0] * P[0][0] + n[1] * P[0][1] + n[2] * P[0][2]) / (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]);
    const zWindow = (((far + near) / (far - near)) * zv + (2 * far * near) / (far - near)) / zv / 2 + 0.5;
    // Snapping the clipped vertices moves them by up to 1/512 pixel: a few 1e-4 in depth here.
    expect(Math.abs(core.referenceProbe(8, 10)!.z - zWindow)).toBeLessThan(1e-3);
  });

  it('interpolates texture coordinates perspective-correctly', () => {
    // Vertices at depths 1, 4 and 8 that land on whole pixels: (2, 14), (14, 14), (8, 2).
    const P = [
      [-0.75, -0.75, -1],
      [3, -3, -4],
      [0, 6, -8],
    ];
    viewMesh(
      P,
      [0, 1, 2],
      [
        [0, 0],
        [1, 0],
        [0, 1],
      ],
    );
    // The analytic value at the centre of pixel (8, 10): where its ray meets the plane,
    // P0 + s (P1 - P0) + t (P2 - P0) = k d, solved by Cramer's rule; (u, v) = (s, t).
    const d = [(8.5 - 8) / 8, (8 - 10.5) / 8, -1];
    const e1 = P[1].map((c, k) => c - P[0][k]),
      e2 = P[2].map((c, k) => c - P[0][k]),
      r = P[0].map((c) => -c);
    const det3 = (a: number[], b: number[], c: number[]) =>
      a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) + c[0] * (a[1] * b[2] - a[2] * b[1]);
    const D = det3(
      e1,
      e2,
      d.map((c) => -c),
    );
    const s =
        det3(
          r,
          e2,
          d.map((c) => -c),
        ) / D,
      t =
        det3(
          e1,
          r,
          d.map((c) => -c),
        ) / D;
    const got = core.referenceProbe(8, 10)!;
    expect(got.id).toBe(0);
    expect(got.uv[0]).toBeCloseTo(s, 9);
    expect(got.uv[1]).toBeCloseTo(t, 9);
    // Interpolating uv affinely in screen space would be far off: b itself.
    const affine = [got.b[1], got.b[2]];
    expect(Math.abs(affine[0] - s) + Math.abs(affine[1] - t)).toBeGreaterThan(0.1);
    expect(toScreen(P[2])).toEqual([8, 2]);
  });
});

describe('error of a picture', () => {
  // T1 (z = 1) lies in front of T0 (z = 0) where they overlap: pixel (5, 5) is in both,
  // (10, 6) only in T1, (0, 0) in neither.
  const setup = () =>
    screenMesh(
      [
        [1, 1, 0],
        [12, 1, 0],
        [1, 12, 0],
        [4, 4, 1],
        [15, 4, 1],
        [4, 15, 1],
      ],
      [0, 1, 2, 3, 4, 5],
    );
  const at = (x: number, y: number) => y * N + x;

  it('is nothing for the half-space frame of an exact scene, and leaves the frame as it was', () => {
    setup();
    core.render();
    const before = core.pixels().rgba,
      depth = core.depth();
    expect(core.error()).toEqual({
      coverage: 0,
      maxDiff: 0,
      meanDiff: 0,
      psnr: Infinity,
      depthOrder: 0,
      winnerDiffers: 0,
      coverageDiffers: 0,
      pixels: N * N,
    });
    expect(core.pixels().rgba).toEqual(before);
    expect(core.depth()).toEqual(depth);
  });

  it('counts colour, coverage and depth-order differences of any picture', () => {
    setup();
    expect(core.referenceIds()[at(5, 5)]).toBe(1);
    core.set({ debug: 'triangles' });
    core.render();
    const ids = core.pixels().rgba,
      picture = core.referencePixels().rgba;
    core.set({ debug: 'none' });
    const withPixel = (a: Uint8ClampedArray, x: number, y: number, c: number) => {
      const b = a.slice();
      new Uint32Array(b.buffer)[at(x, y)] = c;
      return b;
    };
    const e0 = core.pictureError(picture, ids);
    expect([e0.coverage, e0.maxDiff, e0.psnr, e0.depthOrder, e0.winnerDiffers]).toEqual([0, 0, Infinity, 0, 0]);
    // One channel of one pixel off by 10: mean 10 / (3 * 256), PSNR 10 log10(255^2 / (100 / 768)).
    const brighter = picture.slice();
    brighter[4 * at(7, 7)] += 10;
    const e1 = core.pictureError(brighter);
    expect(e1.maxDiff).toBe(10);
    expect(e1.meanDiff).toBeCloseTo(10 / 768, 12);
    expect(e1.psnr).toBeCloseTo(10 * Math.log10((255 * 255 * 768) / 100), 9);
    expect(e1.depthOrder).toBe(-1); // no triangle picture given
    // The loser shown where both cover: a depth-order mistake. Shown where it does not
    // cover: a different winner, but an edge, not an ordering. Drawn on the background: coverage.
    const wrongOrder = core.pictureError(picture, withPixel(ids, 5, 5, triangleColor(0)));
    expect([wrongOrder.depthOrder, wrongOrder.winnerDiffers, wrongOrder.coverageDiffers]).toEqual([1, 1, 0]);
    const moved = core.pictureError(picture, withPixel(ids, 10, 6, triangleColor(0)));
    expect([moved.depthOrder, moved.winnerDiffers, moved.coverageDiffers]).toEqual([0, 1, 0]);
    const spilled = core.pictureError(picture, withPixel(ids, 0, 0, triangleColor(0)));
    expect([spilled.coverage, spilled.coverageDiffers]).toEqual([1 / 256, 1]);
    expect(() => core.pictureError(picture.slice(4), ids)).toThrow(/bytes/);
  });

  it('draws no wireframe, and says so', () => {
    core.set({ shading: 'wireframe' });
    expect(() => core.referenceRender()).toThrow(/wireframe/);
    core.set({ shading: 'flat' });
  });
});

describe('reference on the bunny', () => {
  it('draws 800 x 600 in seconds, and the half-space frame agrees with it', () => {
    core.loadModel(modelBytes('bunny'));
    core.set({
      width: 800,
      height: 600,
      shading: 'phong',
      raster: 'halfspace',
      cull: true,
      zbuffer: true,
      debug: 'none',
      camera: { eye: [0.05, 0.1, 0.25], target: [0, 0, 0] },
    });
    const t0 = performance.now();
    core.referenceRender();
    const ms = performance.now() - t0;
    core.render();
    const e = core.error();
    console.log(`reference bunny 800x600 phong: ${ms.toFixed(0)} ms;`, e);
    expect(ms).toBeLessThan(10_000);
    expect(e.coverage).toBeLessThan(1e-3);
    expect(e.depthOrder).toBeLessThan(100);
    expect(e.psnr).toBeGreaterThan(40);
    expect(core.referenceDepth().every((z) => z >= 0 && z <= 1)).toBe(true);
  });
});
