// @ts-check
// The scenes of the hard cases (docs/design.md, Correctness and error), made in one place for the Vitest suites
// (tests/unit/hard-cases*.test.ts, on the C++ variants), the benchmark
// (bench/hard-cases.mjs, on the renderers in the page) and the labs that hold a
// student's stage to them (9, 11, 14). Plain data: a scene is
// its triangles in world coordinates, the target's size and the camera.
//
// Screen scenes are given in pixels (x right, y down, z towards the eye) under an
// orthographic camera of one world unit a pixel: vertices at multiples of 1/256 pass
// the float transforms exactly, so every renderer snaps them alike. View scenes are
// given in view space: the camera sits at the origin looking down -z.
import { seeded } from './seeded.js';

/** @typedef {{ points: number[][], indices: number[], uvs?: number[][] }} Triangles */
/** Triangles in world coordinates, the target's size and the camera.
 * @typedef {Triangles & { width: number, height: number, camera: import('../engine/options').CameraOptions }} Scene */

/** The orthographic camera mapping world (x, y) to pixel (x, h - y). fovY sees the same
 * height, for a camera that keeps only the field of view (the page's orbit controls).
 * @param {number} w
 * @param {number} h
 * @returns {import('../engine/options').CameraOptions}
 */
export function screenCamera(w, h) {
  return {
    eye: [w / 2, h / 2, 10],
    target: [w / 2, h / 2, 0],
    up: [0, 1, 0],
    projection: 'orthographic',
    orthoHeight: h,
    fovY: (2 * Math.atan(h / 20) * 180) / Math.PI,
    near: 1,
    far: 20,
  };
}

/** @type {import('../engine/options').CameraOptions} */
export const VIEW_CAMERA = { eye: [0, 0, 0], target: [0, 0, -1], up: [0, 1, 0], fovY: 60, near: 0.1, far: 100 };

/** Triangles given in screen pixels, on a w x h target.
 * @param {Triangles} triangles
 * @param {number} [w]
 * @param {number} [h]
 * @returns {Scene}
 */
export function screenScene({ points, indices }, w = 64, h = 64) {
  return {
    points: points.map(([x, y, z = 0]) => [x, h - y, z]),
    indices,
    width: w,
    height: h,
    camera: screenCamera(w, h),
  };
}

/** Triangles given in view space, on a 128 x 96 target unless `camera` says more.
 * @param {Triangles} triangles
 * @param {Partial<import('../engine/options').CameraOptions>} [camera]
 * @param {number} [w]
 * @param {number} [h]
 * @returns {Scene}
 */
export function viewScene({ points, indices, uvs }, camera = {}, w = 128, h = 96) {
  return { points, indices, uvs, width: w, height: h, camera: { ...VIEW_CAMERA, ...camera } };
}

/** Each three points one triangle.
 * @param {number[][]} points
 * @returns {Triangles}
 */
const soup = (points) => ({ points, indices: points.map((_, i) => i) });

// ---- 1, 2: shared edges ---------------------------------------------------------

/** n triangles about (cx, cy), radius r, alternating in winding.
 * @param {number} n
 * @param {number} cx
 * @param {number} cy
 * @param {number} r
 * @returns {Triangles}
 */
export function fan(n, cx, cy, r) {
  const points = [[cx, cy]];
  for (let k = 0; k < n; k++)
    points.push([cx + r * Math.cos((2 * Math.PI * k) / n), cy + r * Math.sin((2 * Math.PI * k) / n)]);
  const indices = [];
  for (let k = 0; k < n; k++) indices.push(...(k % 2 ? [0, 1 + k, 1 + ((k + 1) % n)] : [0, 1 + ((k + 1) % n), 1 + k]));
  return { points, indices };
}

/** The fan of case 1: 1,000 thin triangles about a non-integer centre, on 64 x 64.
 * @type {{ centre: number[], radius: number, scene: Scene }} */
export const FAN = { centre: [31.37, 30.81], radius: 27.3, scene: screenScene(fan(1000, 31.37, 30.81, 27.3)) };

/** An n x n grid jittered by random subpixel offsets, random diagonals and windings.
 * @param {number} seed
 * @param {number} n
 * @param {number} cell
 * @returns {Triangles}
 */
export function jitteredGrid(seed, n, cell) {
  const rnd = seeded(seed),
    points = [],
    indices = [];
  for (let j = 0; j <= n; j++)
    for (let i = 0; i <= n; i++)
      points.push([2.3 + i * cell + (rnd() - 0.5) * cell * 0.6, 1.7 + j * cell + (rnd() - 0.5) * cell * 0.6]);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i,
        b = a + 1,
        c = a + n + 1,
        d = c + 1;
      for (const t of rnd() < 0.5
        ? [
            [a, b, d],
            [a, d, c],
          ]
        : [
            [a, b, c],
            [b, d, c],
          ])
        indices.push(...(rnd() < 0.5 ? t : [t[0], t[2], t[1]]));
    }
  return { points, indices };
}

/** Case 2: 14 x 14 grids on 104 x 104 for three seeds, and a 5 x 4 grid filling 800 x 600,
 * whose edges are hundreds of rows tall (a scanline stepping x by dx/dy in float drifts).
 * @type {Record<string, Scene>} */
export const GRIDS = {
  ...Object.fromEntries(
    [1, 77, 4242].map((seed) => [`grid seed ${seed}`, screenScene(jitteredGrid(seed, 14, 6.9), 104, 104)]),
  ),
  'long-edge grid 800x600': (() => {
    const { points, indices } = jitteredGrid(31337, 5, 150);
    return screenScene({ points: points.map(([x, y]) => [x * 1.04 + 8, y + 4]), indices }, 800, 600);
  })(),
};

// ---- 3, 4: the near plane, the eye, and far off screen ---------------------------

/** Case 3: one triangle each, in view space.
 * @type {Record<string, number[][]>} */
export const NEAR_PLANE = {
  'crossing near': [
    [-2, -1, -3],
    [2, -1.2, -3.5],
    [0.3, 1.5, 1],
  ],
  'behind the eye': [
    [-1, 0, 1],
    [1, 0, 2],
    [0, 1, 1.5],
  ],
  'a vertex at w = 0': [
    [-1.5, 0.5, -2],
    [1.3, 0.8, -2.5],
    [0.2, 2, 0],
  ],
  'a vertex at the eye (its plane holds the eye: a line, no pixels)': [
    [0, 0, 0],
    [1, -1, -4],
    [-1, -1.5, -4],
  ],
  'two vertices behind': [
    [-0.6, -0.4, 0.5],
    [0.7, -0.5, 0.8],
    [0.1, 0.3, -6],
  ],
  'straddling near and far': [
    [-30, -20, -0.05],
    [40, -25, -150],
    [5, 30, -60],
  ],
};

/** Case 3: every near-plane triangle in one scene, interleaved with depth.
 * @returns {Scene}
 */
export const nearPlaneTogether = () => viewScene(soup(Object.values(NEAR_PLANE).flat()));

const F = 1e7;

/** Random edges from ~10^7 away through the view: each triangle's first edge runs through
 * two points in front of the eye, extended 10^3 to 10^7 times their distance each way;
 * its third vertex lies up to 5 * 10^6 off to a side and up to 10^4 deep.
 * @param {number} seed
 * @param {number} n
 * @returns {Triangles}
 */
function farEdges(seed, n) {
  const rnd = seeded(seed),
    points = [];
  while (points.length < 3 * n) {
    const [p, q] = [0, 1].map(() => {
      const z = -(1 + rnd() * 50);
      return [(rnd() - 0.5) * -z, (rnd() - 0.5) * -z * 0.8, z];
    });
    const s = 10 ** (3 + rnd() * 4),
      t = 10 ** (3 + rnd() * 4);
    const a = p.map((v, i) => v + s * (v - q[i])),
      b = q.map((v, i) => v + t * (v - p[i]));
    const c = [(rnd() - 0.5) * F, (rnd() - 0.5) * F, -(1 + rnd() * 1e4)];
    if (![...a, ...b].some((v) => Math.abs(v) > 3e7)) points.push(a, b, c);
  }
  return soup(points);
}

/** Case 4: triangles with vertices 10^7 pixels off screen (on 64 x 64), and in perspective.
 * @type {Record<string, Scene>} */
export const FAR_OFF_SCREEN = {
  'a nearly level edge across the screen': screenScene(
    soup([
      [-F, 10],
      [F, 50],
      [0, F],
    ]),
  ),
  'a diagonal edge, slope 1 - 7.5e-7': screenScene(
    soup([
      [-F, -F + 40],
      [F, F + 25],
      [-F, F],
    ]),
  ),
  'a wedge from a vertex on screen': screenScene(
    soup([
      [30.5, 31.25],
      [F, 3e6],
      [2e6, F],
    ]),
  ),
  'a sliver 2 * 10^7 long, 0.375 wide on screen': screenScene(
    soup([
      [-F, 7.25],
      [-F, 8],
      [F, 57.25],
    ]),
  ),
  'in perspective, 10^4 deep': viewScene(
    soup([
      [-F, -F, -0.5],
      [F, F, -3],
      [-F, F, -1e4],
    ]),
    { far: 1e7 },
  ),
  '40 random edges from 10^7 away, in perspective': viewScene(farEdges(7, 40), { far: 1e7 }),
};

// ---- 5, 6: degenerate, sliver and subpixel triangles ---------------------------

/** Case 5: zero area, repeated and collinear vertices on screen; in view space collinear
 * points, a plane through the eye (edge-on) and a triangle 1e-30 across.
 * @type {{ screen: Scene, view: Scene }} */
export const DEGENERATE = {
  screen: screenScene({
    points: [
      [10.25, 10.5],
      [20.25, 20.5],
      [40.25, 40.5],
      [5.5, 5.5],
      [30.5, 9.5],
      [12.5, 12.5],
      [2.5, 50.5],
      [30.5, 50.5],
      [60.5, 50.5],
      [7.5, 3.5],
      [7.5, 33.5],
      [7.5, 60.5],
    ],
    indices: [0, 1, 2, 3, 3, 4, 5, 5, 5, 6, 7, 8, 9, 10, 11, 2, 1, 0, 8, 6, 7],
  }),
  view: viewScene(
    soup([
      [0, 0, -2],
      [1, 0.5, -4],
      [2, 1, -6],
      [-1, 0, -2],
      [1, 0, -3],
      [0, 0, -5],
      [0.3, 0.2, -3],
      [0.3 + 1e-30, 0.2, -3],
      [0.3, 0.2 + 1e-30, -3],
    ]),
  ),
};

/** Case 6: pairs sharing a 4,000-pixel edge through the centres of row 20 (level), column
 * 40 (upright) and a diagonal, their third vertices 1/256 pixel to either side: aspect
 * about 10^6. Row 20 and column 40 cross the screen (64 centres); the diagonal y = x + 20
 * meets 44.
 * @type {{ centres: number, scene: Scene }[]} */
export const SLIVER_PAIRS = (() => {
  const d = 1 / 256;
  return [
    {
      centres: 64,
      quad: [
        [-2000.5, 20.5],
        [2000.5, 20.5],
        [0.25, 20.5 + d],
        [0.25, 20.5 - d],
      ],
    },
    {
      centres: 64,
      quad: [
        [40.5, -2000.5],
        [40.5, 2000.5],
        [40.5 + d, 3.75],
        [40.5 - d, 3.75],
      ],
    },
    {
      centres: 44,
      quad: [
        [-1000.5, -980.5],
        [1000.5, 1020.5],
        [10.25 + d, 30.25 - d],
        [10.25 - d, 30.25 + d],
      ],
    },
  ].map(({ centres, quad }) => ({ centres, scene: screenScene({ points: quad, indices: [0, 1, 2, 1, 0, 3] }) }));
})();

/** Case 6: 1,500 subpixel triangles and 100 slivers of aspect 10^6, on 64 x 64.
 * @param {number} seed
 * @returns {Scene}
 */
export function randomSubpixel(seed) {
  const rnd = seeded(seed),
    points = [];
  for (let k = 0; k < 1500; k++) {
    const x = 2 + rnd() * 60,
      y = 2 + rnd() * 60,
      s = 0.05 + rnd() * 1.2;
    points.push([x, y], [x + s * (rnd() - 0.5), y + s * (rnd() - 0.5)], [x + s * (rnd() - 0.5), y + s * (rnd() - 0.5)]);
  }
  for (let k = 0; k < 100; k++) {
    const x = 2 + rnd() * 60,
      y = 2 + rnd() * 60,
      a = rnd() * Math.PI,
      L = 20 + rnd() * 40;
    const [dx, dy] = [Math.cos(a) * L, Math.sin(a) * L],
      w = (L / 1e6) * (rnd() < 0.5 ? 1 : -1);
    points.push([x, y], [x + dx, y + dy], [x + dx / 2 - (dy / L) * w, y + dy / 2 + (dx / L) * w]);
  }
  return screenScene(soup(points));
}

/** Case 6 in 3D: 3,000 small triangles and slivers in perspective.
 * @param {number} seed
 * @returns {Scene}
 */
export function perspectiveSubpixel(seed) {
  const rnd = seeded(seed),
    points = [];
  for (let k = 0; k < 3000; k++) {
    const z = -2 - rnd() * 20,
      x = (rnd() - 0.5) * -z * 1.4,
      y = (rnd() - 0.5) * -z,
      s = -z * 0.012 * rnd();
    const sliver = k % 3 === 0,
      L = -z * 0.3;
    const a = [x, y, z],
      b = sliver ? [x + L, y + L * 0.37, z - L * 0.5] : [x + s * rnd(), y + s * rnd(), z + s * rnd()];
    const c = sliver ? [x + L / 2, y + L * 0.185 + L * 1e-6, z - L / 4] : [x - s * rnd(), y + s * rnd(), z - s * rnd()];
    points.push(a, b, c);
  }
  return viewScene(soup(points));
}

// ---- 7: depth order -----------------------------------------------------------------

/** Case 7: two overlapping triangles on one plane, drawn in this order. Under the
 * orthographic camera (24 pixels a unit; near 1 and far 9 make window depth (4 - z) / 8,
 * exact in float) vertices at multiples of 1/8 land on whole pixels and z = x/4 - y/2 is
 * exact: the triangles share one plane exactly, in window depth too, so the first drawn
 * must keep their overlap (`exact`). Under perspective the snapped vertices leave the
 * plane by up to 1/512 pixel, and the nearer after snapping wins.
 * @type {Record<string, { exact: boolean, scene: Scene }>} */
export const COPLANAR = (() => {
  const tri = [
      [-2, -1.5],
      [2.25, -1],
      [0.125, 2],
    ],
    other = [
      [-1.75, 1.25],
      [1.5, -1.625],
      [2.375, 1.875],
    ];
  /** @type {import('../engine/options').CameraOptions} */
  const ortho = {
    eye: [0, 0, 5],
    target: [0, 0, 0],
    up: [0, 1, 0],
    projection: 'orthographic',
    orthoHeight: 5,
    near: 1,
    far: 9,
  };
  const perspective = { ...VIEW_CAMERA, fovY: 50, near: 0.5, far: 50 };
  /** @type {(plane: (x: number, y: number) => number, camera: import('../engine/options').CameraOptions) => Scene} */
  const pair = (plane, camera) => ({
    ...soup([...tri, ...other].map(([x, y]) => [x, y, plane(x, y)])),
    width: 160,
    height: 120,
    camera,
  });
  return {
    'ortho, z = 0': { exact: true, scene: pair(() => 0, ortho) },
    'ortho, tilted': { exact: true, scene: pair((x, y) => x / 4 - y / 2, ortho) },
    'perspective, tilted': { exact: false, scene: pair((x, y) => -6 - x / 4 - y / 2, perspective) },
  };
})();

/** Case 7: two squares 0.98e-3 apart (float-exact) at distance 1,000, near 0.01 and far
 * 10,000, the nearer one or the farther one drawn first; the first two triangles are the
 * first square's.
 * @param {boolean} nearFirst
 * @returns {Scene}
 */
export function planesApart(nearFirst) {
  /** @type {(z: number, s: number) => number[][]} */
  const quad = (z, s) => [
    [-s, -s, z],
    [s, -s, z],
    [s, s, z],
    [-s, s, z],
  ];
  const farther = quad(-1000.0009765625, 300),
    nearer = quad(-1000, 200);
  const [first, second] = nearFirst ? [nearer, farther] : [farther, nearer];
  return {
    points: [...first, ...second],
    indices: [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7],
    width: 160,
    height: 120,
    camera: { ...VIEW_CAMERA, fovY: 30, near: 0.01, far: 10000 },
  };
}

// ---- 9, 10, 11: texture coordinates and lit meshes ------------------------------------

/** Case 9: a plane holding the x axis and a direction 0.1 degree below the view axis, so
 * its normal is 89.9 degrees from the view direction. It runs 200 units away from its near
 * edge; u grows both away (0 to 0.5) and across it (0 to 0.5), so rows see it change too.
 * On screen it is some 60 rows, most of its depth in the last few.
 * @returns {Scene}
 */
export function grazingPlane() {
  const a = (0.1 * Math.PI) / 180,
    L = 200,
    t = [0, -Math.sin(a), -Math.cos(a)],
    q = [0, -0.01, -1];
  const far = q.map((c, k) => c + L * t[k]);
  return viewScene(
    {
      points: [
        [-1.5, q[1], q[2]],
        [1.5, q[1], q[2]],
        [30, far[1], far[2]],
        [-30, far[1], far[2]],
      ],
      indices: [0, 1, 2, 0, 2, 3],
      uvs: [
        [0, 0.3],
        [0.5, 0.3],
        [1, 0.3],
        [0.5, 0.3],
      ],
    },
    { fovY: 2, near: 0.5, far: 500 },
    320,
    240,
  );
}

/** Case 11: a quad seen at an angle with u from 0.125 to 0.875, plus `shift` (exact in
 * float at 10^4 too, where a float's step is 2^-10).
 * @param {number} shift
 * @returns {Scene}
 */
export function shiftedQuad(shift) {
  return {
    points: [
      [-2, -1.5, 0],
      [2, -1.5, -1],
      [2, 1.5, -1.5],
      [-2, 1.5, -0.25],
    ],
    indices: [0, 1, 2, 0, 2, 3],
    uvs: [
      [0.125 + shift, 0.5],
      [0.875 + shift, 0.5],
      [0.875 + shift, 0.5],
      [0.125 + shift, 0.5],
    ],
    width: 200,
    height: 150,
    camera: { eye: [0.5, 0.3, 4], target: [0, 0, -0.5], up: [0, 1, 0], fovY: 45 },
  };
}

/** Case 10: a 12 x 12 height field with collapsed vertices, repeated indices and a vertex
 * no face has area around.
 * @returns {Scene}
 */
export function brokenGrid() {
  const n = 12,
    points = [],
    indices = [];
  for (let j = 0; j <= n; j++)
    for (let i = 0; i <= n; i++) points.push([i / 4 - 1.5, j / 4 - 1.5, 0.3 * Math.sin(i * 0.7) * Math.cos(j * 0.5)]);
  /** @type {(i: number, j: number) => number} */
  const v = (i, j) => j * (n + 1) + i;
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++)
      indices.push(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1));
  points[v(3, 3)] = [...points[v(4, 3)]]; // two vertices at one point: their faces have no area
  points[v(7, 8)] = [...points[v(7, 9)]];
  indices.push(v(5, 5), v(5, 5), v(6, 6), v(2, 9), v(2, 9), v(2, 9)); // repeated vertices
  points.push([0.1, 0.2, 0.3]); // a vertex used only by zero-area faces
  indices.push(points.length - 1, points.length - 1, v(1, 1), points.length - 1, v(4, 3), v(4, 3));
  return {
    points,
    indices,
    width: 160,
    height: 120,
    camera: { eye: [0.4, -2.2, 2.6], target: [0, 0, 0], up: [0, 1, 0], fovY: 45 },
  };
}
