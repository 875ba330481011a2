// The raster stage's coverage and depth on the real module: exact coverage and
// the top-left rule (half-space), the scanline DDA against it, zero-area
// triangles, the z-buffer, the debug views and wireframe lines. Expected coverage
// is computed here from the snapped vertices the screen stage produced, by the
// pixel-centre rule.
import { beforeAll, describe, expect, it } from 'vitest';
import { core, H, init, loadScreenMesh, ORTHO, pixel, setup, triangleColor, W } from './raster-scene';

beforeAll(init);

interface Snapped {
  tris: Uint32Array;
  xy: Int32Array;
  count: number;
}

function overdraw(raster: 'halfspace' | 'dda'): { counts: Uint16Array; snapped: Snapped; written: number } {
  core.set({ raster, debug: 'overdraw' });
  core.render();
  const s = core.screenOutput();
  const snapped = { tris: s.tris.slice(), xy: s.xy.slice(), count: s.count };
  return { counts: core.overdraw().counts, snapped, written: core.stats().pixelsWritten };
}

/**
 * The exact rule, written independently of the C++: a pixel is covered when its
 * centre, nudged by (d, d^2) for an infinitesimal d > 0, is strictly inside. That
 * is the top-left rule: a centre on a left edge moves inside (right), on a top edge
 * moves inside (down), on right and bottom edges it moves out. All values are
 * integers below 2^53, so doubles are exact.
 */
function expectedCoverage({ tris, xy, count }: Snapped): Uint16Array {
  const out = new Uint16Array(W * H);
  for (let t = 0; t < count; t++) {
    const X = [0, 1, 2].map((i) => xy[2 * tris[3 * t + i]]),
      Y = [0, 1, 2].map((i) => xy[2 * tris[3 * t + i] + 1]);
    const area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
    if (area === 0) continue;
    const s = Math.sign(area);
    const x0 = Math.max(0, Math.floor(Math.min(...X) / 256) - 1),
      x1 = Math.min(W - 1, Math.ceil(Math.max(...X) / 256));
    const y0 = Math.max(0, Math.floor(Math.min(...Y) / 256) - 1),
      y1 = Math.min(H - 1, Math.ceil(Math.max(...Y) / 256));
    for (let py = y0; py <= y1; py++)
      for (let px = x0; px <= x1; px++) {
        const P = 256 * px + 128,
          Q = 256 * py + 128;
        let inside = true;
        for (let i = 0; i < 3 && inside; i++) {
          const j = (i + 1) % 3,
            dx = s * (X[j] - X[i]),
            dy = s * (Y[j] - Y[i]);
          const e = dx * (Q - Y[i]) - dy * (P - X[i]);
          const nudged = e !== 0 ? e : dy !== 0 ? -dy : dx; // e + (-dy) d + dx d^2
          inside = nudged > 0;
        }
        if (inside) out[py * W + px]++;
      }
  }
  return out;
}

function histogram(counts: Uint16Array): Record<number, number> {
  const h: Record<number, number> = {};
  for (const c of counts) h[c] = (h[c] ?? 0) + 1;
  return h;
}

function sum(a: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i];
  return s;
}

// A quad of two triangles sharing the diagonal A-C, which passes through 13 pixel
// centres (its direction is 12 * (2, 3) from a centre): the tie rule decides them.
const QUAD = [
  [10.5, 7.5],
  [50.25, 15.75],
  [34.5, 43.5],
  [6.125, 30.375],
];

// A fan of n thin triangles about a non-integer centre, alternately wound.
function fan(n: number, cx = 31.37, cy = 30.81, r = 27.3) {
  const points = [[cx, cy]];
  for (let k = 0; k < n; k++)
    points.push([cx + r * Math.cos((2 * Math.PI * k) / n), cy + r * Math.sin((2 * Math.PI * k) / n)]);
  const indices: number[] = [];
  for (let k = 0; k < n; k++) {
    const a = 1 + k,
      b = 1 + ((k + 1) % n);
    indices.push(...(k % 2 ? [0, a, b] : [0, b, a]));
  }
  return { points, indices };
}

// A jittered grid, each cell split along a random diagonal, random windings.
function grid(seed: number) {
  let s = seed;
  const rnd = () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32;
  const N = 8,
    points: number[][] = [],
    indices: number[] = [];
  for (let j = 0; j <= N; j++)
    for (let i = 0; i <= N; i++) {
      const inner = i > 0 && i < N && j > 0 && j < N;
      points.push([3 + i * 7.25 + (inner ? (rnd() - 0.5) * 4 : 0), 2.5 + j * 7.375 + (inner ? (rnd() - 0.5) * 4 : 0)]);
    }
  for (let j = 0; j < N; j++)
    for (let i = 0; i < N; i++) {
      const a = j * (N + 1) + i,
        b = a + 1,
        c = a + N + 1,
        d = c + 1;
      const two =
        rnd() < 0.5
          ? [
              [a, b, d],
              [a, d, c],
            ]
          : [
              [a, b, c],
              [b, d, c],
            ];
      for (const t of two) indices.push(...(rnd() < 0.5 ? t : [t[0], t[2], t[1]]));
    }
  return { points, indices };
}

describe('half-space coverage', () => {
  it('covers every pixel of a two-triangle quad exactly once, by the pixel-centre rule', () => {
    setup();
    for (const indices of [
      [0, 1, 2, 0, 2, 3],
      [0, 2, 1, 0, 3, 2],
      [0, 1, 2, 2, 3, 0],
    ]) {
      loadScreenMesh(QUAD, indices);
      const { counts, snapped, written } = overdraw('halfspace');
      // The vertices landed where they were put (they are multiples of 1/256).
      expect(Array.from(snapped.xy.slice(0, 8))).toEqual(QUAD.flat().map((c) => c * 256));
      const expected = expectedCoverage(snapped);
      expect(Math.max(...expected)).toBe(1);
      expect(Array.from(counts)).toEqual(Array.from(expected));
      expect(histogram(counts)[1]).toBeGreaterThan(900);
      expect(written).toBe(sum(counts));
    }
  });

  it('leaves no gap and no double hit in a fan of 1,000 thin triangles', () => {
    setup();
    const { points, indices } = fan(1000);
    loadScreenMesh(points, indices);
    const { counts, snapped } = overdraw('halfspace');
    const expected = expectedCoverage(snapped);
    expect(Math.max(...counts)).toBe(1);
    expect(Array.from(counts)).toEqual(Array.from(expected));
    // Every pixel whose centre is well inside the polygon is covered.
    for (let y = 0; y < H; y++)
      for (let x = 0; x < W; x++)
        if (Math.hypot(x + 0.5 - 31.37, y + 0.5 - 30.81) < 27.2) expect(counts[y * W + x]).toBe(1);
  });

  it('stays exact for large triangles reaching far off screen (the 64-bit edge path)', () => {
    // 4 pixels per unit: four triangles thousands of pixels across meet on screen.
    // Their edge functions reach ~2^40 on screen, far past what 32 bits hold.
    setup({ camera: { ...ORTHO, eye: [8, 8, 10], target: [8, 8, 0], orthoHeight: 16 } });
    const points = [
      [-1500.1, -1000.3],
      [1900.7, 20.2],
      [90.9, 1400.3],
      [-1260.6, 190.05],
      [7.3, 7.9],
    ];
    core.loadMesh({
      positions: new Float32Array(points.flatMap(([x, y]) => [x, y, 0])),
      indices: new Uint32Array([0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4]),
    });
    core.setObjectTransform(0, { translate: [0, 0, 0] });
    for (const raster of ['halfspace', 'dda'] as const) {
      const { counts, snapped } = overdraw(raster);
      expect(Array.from(counts), raster).toEqual(Array.from(expectedCoverage(snapped)));
      expect(histogram(counts)[1]).toBeGreaterThan(3000);
    }
  });

  it('draws nothing for zero-area triangles', () => {
    setup();
    loadScreenMesh(
      [
        [10.25, 10.5],
        [20.25, 20.5],
        [40.25, 40.5],
        [5.5, 5.5],
        [30.5, 9.5],
        [2.5, 50.5],
        [30.5, 50.5],
        [60.5, 50.5],
        [12.5, 12.5],
      ],
      [0, 1, 2, 3, 3, 4, 5, 6, 7, 8, 8, 8, 2, 1, 0],
    );
    for (const raster of ['halfspace', 'dda'] as const) {
      const { counts, written } = overdraw(raster);
      expect(sum(counts)).toBe(0);
      expect(written).toBe(0);
      core.set({ debug: 'none' });
      core.render();
      expect(core.stats().pixelsWritten).toBe(0);
    }
  });
});

describe('DDA scanline coverage', () => {
  it('fills the same interior as the exact rule; double hits on shared edges are reported', () => {
    setup();
    const scenes = { quad: { points: QUAD, indices: [0, 1, 2, 0, 2, 3] }, fan: fan(1000), grid: grid(12345) };
    for (const [name, { points, indices }] of Object.entries(scenes)) {
      loadScreenMesh(points, indices);
      const exact = overdraw('halfspace').counts;
      const dda = overdraw('dda').counts;
      let doubles = 0,
        gaps = 0,
        extra = 0,
        differ = 0;
      const at = (c: Uint16Array, x: number, y: number) => (x < 0 || y < 0 || x >= W || y >= H ? 0 : c[y * W + x]);
      for (let y = 0; y < H; y++)
        for (let x = 0; x < W; x++) {
          const e = exact[y * W + x],
            d = dda[y * W + x];
          if (d > 1) doubles++;
          if (e && !d) gaps++;
          if (!e && d) extra++;
          if (e !== d) differ++;
          const ring = [at(exact, x - 1, y), at(exact, x + 1, y), at(exact, x, y - 1), at(exact, x, y + 1)];
          // Away from the outline the DDA must fill every pixel, and draw nothing well outside it.
          if (e === 1 && ring.every((c) => c === 1)) expect(d, `${name} hole at ${x},${y}`).toBeGreaterThanOrEqual(1);
          if (e === 0 && ring.every((c) => c === 0)) expect(d, `${name} spill at ${x},${y}`).toBe(0);
        }
      console.log(
        `dda ${name}: ${doubles} double hits, ${gaps} gaps, ${extra} extra, ${differ} pixels differ from the exact rule`,
      );
    }
  });
});

describe('z-buffer', () => {
  // Two triangles that pierce each other along x = 32: A rises towards +x (nearer the
  // eye), B falls. Left of the line B is in front, right of it A.
  const A = [
    [4, 6, -2.8],
    [60, 6, 2.8],
    [32, 58, 0],
  ];
  const B = [
    [4, 10, 2.8],
    [60, 10, -2.8],
    [32, 60, 0],
  ];

  for (const raster of ['halfspace', 'dda'] as const)
    it(`keeps the nearer surface on each side of the intersection (${raster})`, () => {
      setup({ raster, debug: 'triangles' });
      for (const [first, second, idFirst] of [
        [A, B, 'A'],
        [B, A, 'B'],
      ] as const) {
        loadScreenMesh([...first, ...second], [0, 1, 2, 3, 4, 5]);
        core.set({ debug: 'triangles' });
        core.render();
        const { rgba } = core.pixels();
        const idA = idFirst === 'A' ? 0 : 1,
          idB = 1 - idA;
        for (let y = 16; y < 29; y++) {
          // columns inside both triangles on these rows
          for (const x of [18, 24, 31]) expect(pixel(rgba, x, y), `${x},${y}`).toBe(triangleColor(idB));
          for (const x of [32, 40, 46]) expect(pixel(rgba, x, y), `${x},${y}`).toBe(triangleColor(idA));
        }
      }
    });

  it('gives a pixel to the first triangle drawn when depths are equal', () => {
    setup({ debug: 'triangles' });
    loadScreenMesh(
      [
        [4, 4],
        [60, 8],
        [8, 60],
        [6, 6],
        [58, 4],
        [40, 58],
      ],
      [0, 1, 2, 3, 4, 5],
    );
    for (const raster of ['halfspace', 'dda'] as const) {
      core.set({ raster });
      core.render();
      const { rgba } = core.pixels();
      expect(pixel(rgba, 20, 20)).toBe(triangleColor(0));
      expect(pixel(rgba, 30, 12)).toBe(triangleColor(0));
    }
  });
});

describe('debug views', () => {
  it('shows the view-space normal and the window depth', () => {
    setup({ debug: 'normals' });
    loadScreenMesh(QUAD, [0, 3, 2, 0, 2, 1]); // counter-clockwise in the world (y up): facing the eye
    core.render();
    expect(pixel(core.pixels().rgba, 30, 25)).toBe(0xffff8080); // (0, 0, 1) * 0.5 + 0.5
    core.set({ debug: 'depth' });
    core.render();
    // z = 0 is 10 in front of the eye; orthographic window depth (10 - 1) / (20 - 1).
    const grey = Math.round((1 - 9 / 19) * 255);
    expect(pixel(core.pixels().rgba, 30, 25)).toBe((0xff000000 | (grey << 16) | (grey << 8) | grey) >>> 0);
  });
});

describe('wireframe', () => {
  it('draws the edges one pixel wide and leaves the inside alone', () => {
    setup({ shading: 'wireframe' });
    loadScreenMesh(
      [
        [8.5, 8.5],
        [8.5, 56.5],
        [56.5, 8.5],
      ],
      [0, 1, 2],
    );
    core.render();
    const { rgba } = core.pixels();
    const line = 0xffd8e0e8,
      background = pixel(rgba, 2, 2);
    for (const [x, y] of [
      [8, 8],
      [30, 8],
      [55, 8],
      [8, 30],
      [8, 55],
      [32, 32],
      [20, 44],
      [50, 14],
    ])
      expect(pixel(rgba, x, y), `${x},${y}`).toBe(line);
    for (const [x, y] of [
      [20, 20],
      [30, 9],
      [9, 30],
      [31, 31],
      [33, 33],
    ])
      expect(pixel(rgba, x, y), `${x},${y}`).toBe(background);
  });
});
