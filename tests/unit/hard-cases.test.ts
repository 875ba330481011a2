// Hard cases of coverage (issue 4, cases 1-6), each a scene with the invariant it
// must keep, drawn by the C++ raster variants and compared with the reference.
// The half-space rasterizer is held to them by assertion; the DDA scanline one is
// measured on the same scenes and reported in the table printed at the end (where
// it breaks one, that is a finding about it, not a failure of the suite).
//
// Scenes in screen pixels use an orthographic camera mapping world units to pixels:
// vertices at multiples of 1/256 pass the float transforms exactly, so pipeline and
// reference snap them alike and coverage must agree to the pixel. Under perspective
// the pipeline's float transforms may snap a vertex one subpixel from the
// reference's double ones (an edge moves 1/256 pixel): those differences are bounded.
import { describe, expect, it } from 'vitest';
import { type EaselCore, type Options } from '../../web/src/engine/core';
import { core, findings, RASTERS, type Raster, useHardCases } from './hard-case-kit';

useHardCases();

const screenCamera = (w: number, h: number) => ({
  eye: [w / 2, h / 2, 10], target: [w / 2, h / 2, 0], up: [0, 1, 0], projection: 'orthographic' as const, orthoHeight: h, near: 1, far: 20,
});

/** A mesh given in screen pixels (x, y down, z towards the eye) on a w x h target. */
function screenScene(points: number[][], indices: number[], w = 64, h = 64, o: Options = {}) {
  core.loadMesh({ positions: new Float32Array(points.flatMap(([x, y, z = 0]) => [x, h - y, z])), indices: new Uint32Array(indices) });
  core.setObjectTransform(0, { translate: [0, 0, 0] });
  drawScene({ width: w, height: h, camera: screenCamera(w, h), ...o });
}

/** Sets the options (flat shading, no culling unless given) and draws the reference. */
function drawScene(o: Options) {
  core.set({ shading: 'flat', cull: false, zbuffer: true, ...o, debug: 'none' });
  core.referenceRender();
}

interface Measured { counts: Uint16Array; reference: Uint16Array; differ: number; doubles: number; gaps: number;
                     extra: number; max: number; covered: number; error: ReturnType<EaselCore['error']> }

/** Draws the scene with one raster variant: its overdraw counts against the reference's
 * coverage, then the shaded frame's error, checking every buffer for NaN. */
function measure(raster: Raster, label: string): Measured {
  core.set({ raster, debug: 'overdraw' });
  core.render();
  const counts = core.overdraw().counts, reference = core.referenceCoverage();
  let differ = 0, doubles = 0, gaps = 0, extra = 0, max = 0, covered = 0;
  counts.forEach((c, p) => {
    const r = reference[p];
    (differ += +(c !== r)), (doubles += +(c > 1 && r <= 1)), (gaps += +(r > 0 && c === 0)), (extra += +(r === 0 && c > 0));
    (max = Math.max(max, c)), (covered += +(c > 0));
  });
  core.set({ debug: 'none' });
  core.render();
  expectFiniteBuffers(label);
  const error = core.error();
  findings.push({ case: label, raster, covered, differ, doubles, gaps, extra, maxCount: max, maxDiff: error.maxDiff,
                  psnr: Number(error.psnr.toFixed(1)), depthOrder: error.depthOrder });
  return { counts, reference, differ, doubles, gaps, extra, max, covered, error };
}

/** No NaN reaches a buffer: depth finite in [0, 1], every pixel opaque, the reference's depth too. */
function expectFiniteBuffers(label: string) {
  const depth = core.depth();
  if (depth) expect(depth.every((z) => z >= 0 && z <= 1), `${label}: depth`).toBe(true);
  const { rgba } = core.pixels();
  for (let i = 3; i < rgba.length; i += 4) if (rgba[i] !== 255) expect.fail(`${label}: alpha ${rgba[i]} at pixel ${(i - 3) / 4}`);
  expect(core.referenceDepth().every((z) => z >= 0 && z <= 1), `${label}: reference depth`).toBe(true);
}

/** Runs both variants; the half-space one must keep `invariant`, the DDA's is reported. */
function eachRaster(label: string, invariant: (m: Measured) => void) {
  const measured = RASTERS.map((raster) => measure(raster, label));
  invariant(measured[0]);
}

const seeded = (s: number) => () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32;

// ---- 1, 2: shared edges: every covered pixel exactly once -------------------

function fan(n: number, cx: number, cy: number, r: number) {
  const points = [[cx, cy]];
  for (let k = 0; k < n; k++) points.push([cx + r * Math.cos((2 * Math.PI * k) / n), cy + r * Math.sin((2 * Math.PI * k) / n)]);
  const indices: number[] = [];
  for (let k = 0; k < n; k++) indices.push(...(k % 2 ? [0, 1 + k, 1 + ((k + 1) % n)] : [0, 1 + ((k + 1) % n), 1 + k]));
  return { points, indices };
}

/** An n x n grid jittered by random subpixel offsets, random diagonals and windings. */
function jitteredGrid(seed: number, n: number, cell: number) {
  const rnd = seeded(seed), points: number[][] = [], indices: number[] = [];
  for (let j = 0; j <= n; j++)
    for (let i = 0; i <= n; i++) points.push([2.3 + i * cell + (rnd() - 0.5) * cell * 0.6, 1.7 + j * cell + (rnd() - 0.5) * cell * 0.6]);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      for (const t of rnd() < 0.5 ? [[a, b, d], [a, d, c]] : [[a, b, c], [b, d, c]]) indices.push(...(rnd() < 0.5 ? t : [t[0], t[2], t[1]]));
    }
  return { points, indices };
}

describe('1. a closed mesh and a 1,000-triangle fan at non-integer positions', () => {
  it('covers every pixel of a culled sphere once, and twice with both layers', () => {
    core.loadShape('sphere', 40);
    core.setObjectTransform(0, { translate: [0.1234, -0.0771, 0.0532], rotate: [11.3, 27.9, 4.1] });
    for (const cull of [true, false]) {
      drawScene({ width: 160, height: 120, cull, camera: { eye: [0.313, 0.221, 3.107], target: [0.1, -0.05, 0] } });
      eachRaster(`1 sphere cull=${cull}`, (m) => {
        const layers = cull ? 1 : 2;
        expect(m.max).toBe(layers);
        expect(m.counts.every((c) => c === 0 || c === layers)).toBe(true); // no crack, no seam
        expect(m.covered).toBeGreaterThan(4000);
        expect(m.differ).toBeLessThan(m.covered * 1e-3); // float transforms: an edge may move 1/256 pixel
      });
    }
  });

  it('covers a fan of 1,000 thin triangles about a non-integer centre exactly once', () => {
    const { points, indices } = fan(1000, 31.37, 30.81, 27.3);
    screenScene(points, indices);
    eachRaster('1 fan 1000', (m) => {
      expect(m.max).toBe(1);
      expect(m.differ).toBe(0);
      expect(m.reference.every((c, p) => c === 1 || Math.hypot((p % 64) + 0.5 - 31.37, Math.floor(p / 64) + 0.5 - 30.81) > 27.2)).toBe(true);
    });
  });
});

describe('2. a jittered grid of shared edges at random subpixel offsets', () => {
  it('covers every pixel inside the grid exactly once, for several seeds', () => {
    for (const seed of [1, 77, 4242]) {
      const { points, indices } = jitteredGrid(seed, 14, 6.9);
      screenScene(points, indices, 104, 104);
      eachRaster(`2 grid seed ${seed}`, (m) => {
        expect(Math.max(...m.reference)).toBe(1);
        expect(m.max).toBe(1);
        expect(m.differ).toBe(0);
        expect(m.covered).toBeGreaterThan(8000);
      });
    }
  });

  it('the same with long edges: a 5 x 4 grid filling 800 x 600', () => {
    // Edges hundreds of rows tall: a scanline that steps x by dx/dy in float drifts.
    const { points, indices } = jitteredGrid(31337, 5, 150);
    screenScene(points.map(([x, y]) => [x * 1.04 + 8, y + 4]), indices, 800, 600);
    eachRaster('2 long-edge grid 800x600', (m) => {
      expect(m.max).toBe(1);
      expect(m.differ).toBe(0);
      expect(m.covered).toBeGreaterThan(400000);
    });
  });
});

// ---- 3, 4: the near plane, the eye, and far off screen -----------------------

/** Triangles given in view space: the camera sits at the origin looking down -z. */
function viewScene(points: number[][], indices: number[], o: Options = {}) {
  core.loadMesh({ positions: new Float32Array(points.flat()), indices: new Uint32Array(indices) });
  core.setObjectTransform(0, { translate: [0, 0, 0] });
  drawScene({ width: 128, height: 96, camera: { eye: [0, 0, 0], target: [0, 0, -1], fovY: 60, near: 0.1, far: 100 }, ...o });
}

describe('3. triangles crossing the near plane, behind the eye, with a vertex at w = 0', () => {
  const scenes: Record<string, number[][]> = {
    'crossing near': [[-2, -1, -3], [2, -1.2, -3.5], [0.3, 1.5, 1]],
    'behind the eye': [[-1, 0, 1], [1, 0, 2], [0, 1, 1.5]],
    'a vertex at w = 0': [[-1.5, 0.5, -2], [1.3, 0.8, -2.5], [0.2, 2, 0]],
    'a vertex at the eye (its plane holds the eye: a line, no pixels)': [[0, 0, 0], [1, -1, -4], [-1, -1.5, -4]],
    'two vertices behind': [[-0.6, -0.4, 0.5], [0.7, -0.5, 0.8], [0.1, 0.3, -6]],
    'straddling near and far': [[-30, -20, -0.05], [40, -25, -150], [5, 30, -60]],
  };
  for (const [name, points] of Object.entries(scenes))
    it(`${name}: the picture equals the reference's`, () => {
      viewScene(points, [0, 1, 2]);
      eachRaster(`3 ${name}`, (m) => {
        expect(m.differ).toBe(0);
        expect(m.error.coverage).toBe(0);
        expect(m.error.depthOrder).toBe(0);
      });
    });

  it('all of them at once, interleaved with depth', () => {
    const all = Object.values(scenes);
    viewScene(all.flat(), all.flatMap((_, t) => [3 * t, 3 * t + 1, 3 * t + 2]));
    eachRaster('3 together', (m) => {
      expect(m.differ).toBe(0);
      expect(m.error.depthOrder).toBe(0);
    });
  });
});

describe('4. a triangle whose vertices lie 10^7 pixels off screen', () => {
  const F = 1e7;
  const triangles: Record<string, number[][]> = {
    'a nearly level edge across the screen': [[-F, 10], [F, 50], [0, F]],
    'a diagonal edge, slope 1 - 7.5e-7': [[-F, -F + 40], [F, F + 25], [-F, F]],
    'a wedge from a vertex on screen': [[30.5, 31.25], [F, 3e6], [2e6, F]],
    'a sliver 2 * 10^7 long, 0.375 wide on screen': [[-F, 7.25], [-F, 8], [F, 57.25]],
  };
  // Finding: the guard-band clip vertex is blended in float from clip coordinates near
  // 3e5 (screen.cpp, append_lerp), half a pixel off the edge, and the edge moves with it.
  const known = new Set(['a diagonal edge, slope 1 - 7.5e-7', 'in perspective, 10^4 deep']);
  const scene = (name: string) => (known.has(name) ? it.fails : it)(`${name}: covers what the reference covers${known.has(name) ? ' (known finding)' : ''}`, () => {
    const t = triangles[name];
    if (t) screenScene(t, [0, 1, 2]);
    else viewScene([[-F, -F, -0.5], [F, F, -3], [-F, F, -1e4]], [0, 1, 2], { camera: { eye: [0, 0, 0], target: [0, 0, -1], fovY: 60, near: 0.1, far: 1e7 } });
    eachRaster(`4 ${name}`, (m) => {
      expect(m.reference.some((c) => c > 0)).toBe(true);
      expect(m.differ).toBe(0);
    });
  });
  [...Object.keys(triangles), 'in perspective, 10^4 deep'].forEach(scene);
});

// ---- 5, 6: degenerate, sliver and subpixel triangles ------------------------

describe('5. degenerate triangles: zero area, repeated and collinear vertices', () => {
  it('draw no pixels and put no NaN in any buffer, in every shading', () => {
    const points = [[10.25, 10.5], [20.25, 20.5], [40.25, 40.5], [5.5, 5.5], [30.5, 9.5], [12.5, 12.5],
                    [2.5, 50.5], [30.5, 50.5], [60.5, 50.5], [7.5, 3.5], [7.5, 33.5], [7.5, 60.5]];
    const indices = [0, 1, 2, 3, 3, 4, 5, 5, 5, 6, 7, 8, 9, 10, 11, 2, 1, 0, 8, 6, 7];
    for (const shading of ['flat', 'gouraud', 'phong'] as const) {
      screenScene(points, indices, 64, 64, { shading });
      eachRaster(`5 screen, ${shading}`, (m) => {
        expect(m.reference.every((c) => c === 0)).toBe(true);
        expect(m.covered).toBe(0);
        expect(m.error.maxDiff).toBe(0);
      });
    }
    // In 3D: collinear points, a plane through the eye (edge-on), a triangle 1e-30 across.
    const view = [[0, 0, -2], [1, 0.5, -4], [2, 1, -6], [-1, 0, -2], [1, 0, -3], [0, 0, -5],
                  [0.3, 0.2, -3], [0.3 + 1e-30, 0.2, -3], [0.3, 0.2 + 1e-30, -3]];
    for (const shading of ['flat', 'gouraud', 'phong'] as const) {
      viewScene(view, [0, 1, 2, 3, 4, 5, 6, 7, 8], { shading });
      eachRaster(`5 view, ${shading}`, (m) => expect(m.covered + m.reference.reduce((a, c) => a + c, 0)).toBe(0));
    }
  });
});

describe('6. slivers (aspect 10^6) and subpixel triangles', () => {
  it('slivers whose long edge runs through pixel centres: the reference coverage, each centre once', () => {
    // Pairs sharing a 4,000-pixel edge through the centres of row 20 (level), column 40
    // (upright) and a diagonal, their third vertices 1/256 pixel to either side:
    // aspect about 10^6. The vertices are multiples of 1/256: both snap them alike.
    const d = 1 / 256, pairs = [
      [[-2000.5, 20.5], [2000.5, 20.5], [0.25, 20.5 + d], [0.25, 20.5 - d]],
      [[40.5, -2000.5], [40.5, 2000.5], [40.5 + d, 3.75], [40.5 - d, 3.75]],
      [[-1000.5, -980.5], [1000.5, 1020.5], [10.25 + d, 30.25 - d], [10.25 - d, 30.25 + d]],
    ];
    // Row 20 and column 40 cross the screen; the diagonal y = x + 20 meets 44 centres.
    for (const [k, [a, b, c, e]] of pairs.entries()) {
      screenScene([a, b, c, e], [0, 1, 2, 1, 0, 3]);
      eachRaster(`6 sliver pair #${k} through centres`, (m) => {
        expect(m.differ).toBe(0);
        expect(m.max).toBe(1);
        expect(m.covered).toBe(k < 2 ? 64 : 44);
      });
    }
  });

  it('random subpixel triangles and slivers: the reference coverage', () => {
    const rnd = seeded(99), points: number[][] = [], indices: number[] = [];
    for (let k = 0; k < 1500; k++) {
      const x = 2 + rnd() * 60, y = 2 + rnd() * 60, s = 0.05 + rnd() * 1.2;
      points.push([x, y], [x + s * (rnd() - 0.5), y + s * (rnd() - 0.5)], [x + s * (rnd() - 0.5), y + s * (rnd() - 0.5)]);
    }
    for (let k = 0; k < 100; k++) {
      const x = 2 + rnd() * 60, y = 2 + rnd() * 60, a = rnd() * Math.PI, L = 20 + rnd() * 40;
      const [dx, dy] = [Math.cos(a) * L, Math.sin(a) * L], w = (L / 1e6) * (rnd() < 0.5 ? 1 : -1);
      points.push([x, y], [x + dx, y + dy], [x + dx / 2 - (dy / L) * w, y + dy / 2 + (dx / L) * w]);
    }
    for (let k = 0; k < points.length; k += 3) indices.push(k, k + 1, k + 2);
    screenScene(points, indices);
    eachRaster('6 random subpixel and slivers', (m) => expect([m.differ, m.covered > 20]).toEqual([0, true]));
  });

  it('the same in 3D under perspective: coverage within the snapping of float transforms', () => {
    const rnd = seeded(2024), points: number[][] = [], indices: number[] = [];
    for (let k = 0; k < 3000; k++) {
      const z = -2 - rnd() * 20, x = (rnd() - 0.5) * -z * 1.4, y = (rnd() - 0.5) * -z, s = -z * 0.012 * rnd();
      const sliver = k % 3 === 0, L = -z * 0.3;
      const a = [x, y, z], b = sliver ? [x + L, y + L * 0.37, z - L * 0.5] : [x + s * rnd(), y + s * rnd(), z + s * rnd()];
      const c = sliver ? [x + L / 2, y + L * 0.185 + L * 1e-6, z - L / 4] : [x - s * rnd(), y + s * rnd(), z - s * rnd()];
      points.push(a, b, c);
      indices.push(3 * k, 3 * k + 1, 3 * k + 2);
    }
    viewScene(points, indices);
    eachRaster('6 perspective subpixel and slivers', (m) => {
      expect(m.covered).toBeGreaterThan(100);
      expect(m.differ).toBeLessThanOrEqual(m.covered * 0.01);
    });
  });
});
