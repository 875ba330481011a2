// Lab 14, Robustness: the raster stage made exact. The checks are the hard
// cases of the pipeline's own test suite (web/src/labs/hard-case-scenes.js), each
// scene drawn whole by the student's stage and by the reference's exact
// half-space rasterizer: the pictures must agree to the pixel. Where a fill
// rule is at stake, each triangle is also drawn alone and the check counts how
// many triangles covered each pixel: exactly one inside a mesh.
import { pictureFinding, type Check, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { loadHardCase, worstCase } from '../hard-case-checks';
import { pictureCheck } from '../scene-checks';
import type { LabRunner } from '../lab-runner';
import type { Options } from '../../engine/options';
import { H, W, countPicture, loadTriangles, offGridPairs, only, type Tri } from '../raster-checks';
import {
  COPLANAR,
  DEGENERATE,
  FAN,
  FAR_OFF_SCREEN,
  GRIDS,
  NEAR_PLANE,
  nearPlaneTogether,
  perspectiveSubpixel,
  planesApart,
  randomSubpixel,
  SLIVER_PAIRS,
  viewScene,
  type Scene,
} from '../hard-case-scenes.js';
import performanceLab from '../13-performance/lab';

// The live scene is lab 13's two teapots: the raster stage made fast there is made exact here.
const { scene, view } = performanceLab;

interface Case {
  name: string;
  scene: Scene;
  /** Over flat, z-buffered, unculled. */
  options?: Options;
  /** One r g b per vertex, so that each triangle shows in its own colour. */
  colours?: Float32Array;
}

const named = (cases: Record<string, Scene>, prefix = ''): Case[] =>
  Object.entries(cases).map(([name, scene]) => ({ name: prefix + name, scene }));

/** Each scene drawn whole, by the student's stage and the reference's: the same pictures, to the pixel. */
function samePictures(id: string, title: string, what: string, cases: () => Case[]): Check {
  return {
    id,
    title,
    run(runner): Finding {
      const results = cases().map(({ name, scene: s, colours, options }) => {
        loadHardCase(runner, s, options ?? {}, colours);
        const yours = runner.run(true, 'raster'),
          reference = runner.run(false, 'raster');
        return { name, finding: pictureFinding(name, s.width, s.height, yours.pixels, reference.pixels, 0) };
      });
      return worstCase(
        `your picture of each of ${results.length} ${what} against the exact reference's, to the pixel (the pictures: the scene that differs most)`,
        results,
      );
    },
  };
}

interface Cover {
  /** How many of the scene's triangles cover each pixel, each drawn alone (up to 255). */
  counts: Uint8Array;
  /** The last triangle that covered each pixel, -1 for none. */
  owners: Int32Array;
  /** Pixels covered outside the box of their triangle's corners. */
  outside: number;
}

/** The box of triangle t's corners in pixels, y down (a screen scene's world y is up), widened by the snap to 1/256: x0 x1 y0 y1. */
function box(s: Scene, t: number): number[] {
  const corners = [0, 1, 2].map((k) => s.points[s.indices[3 * t + k]]);
  const xs = corners.map((c) => c[0]),
    ys = corners.map((c) => s.height - c[1]),
    snap = 1 / 256;
  return [Math.min(...xs) - snap, Math.max(...xs) + snap, Math.min(...ys) - snap, Math.max(...ys) + snap];
}

/** Each triangle of a scene given in screen pixels drawn alone: what covered each pixel. */
function cover(runner: LabRunner, student: boolean, s: Scene): Cover {
  const counts = new Uint8Array(s.width * s.height),
    owners = new Int32Array(counts.length).fill(-1);
  let outside = 0;
  for (let t = 0; t < s.indices.length / 3; t++) {
    const [x0, x1, y0, y1] = box(s, t);
    const { pixels } = runner.run(student, 'raster', only(t));
    for (let p = 0; p < counts.length; p++) {
      if (!(pixels[4 * p] | pixels[4 * p + 1] | pixels[4 * p + 2])) continue;
      if (counts[p] < 255) counts[p]++;
      owners[p] = t;
      const x = (p % s.width) + 0.5,
        y = Math.floor(p / s.width) + 0.5;
      if (x < x0 || x > x1 || y < y0 || y > y1) outside++;
    }
  }
  return { counts, owners, outside };
}

/** What the counts and owners say, the box's wrap first: it explains the rest. */
function coverDetail(twice: number, gaps: number, differing: number, owned: number, outside: number): string {
  if (outside > 0) {
    return (
      `${outside} pixels covered outside their own triangle's box: a box not clamped to the framebuffer (columns 0 to width - 1, rows 0 to height - 1) runs a row past the right side on into the next; ` +
      `${differing} pixels differ from the reference's counts`
    );
  }
  if (differing > 0) {
    return `${twice} pixels covered more often than the reference covers them, twice or more (double hits on shared edges), ${gaps} covered by none where the reference covers them (cracks); ${differing} differ from the reference's counts`;
  }
  if (owned > 0)
    return `${owned} pixels covered as often as the reference covers them, but last by another triangle than the reference's: centres on a shared edge given to the wrong side of it`;
  return 'every pixel covered as often as the reference covers it, by the same triangle';
}

/** Meshes whose triangles share edges: every pixel covered as often as the reference covers it, inside exactly once. */
function sharedEdges(runner: LabRunner): Finding {
  const cases: Case[] = [
    { name: 'the fan of 1,000 thin triangles', scene: FAN.scene },
    ...named(GRIDS, 'the '),
    ...SLIVER_PAIRS.map(({ scene: s }, k) => ({ name: `sliver pair ${k + 1} on a line of centres`, scene: s })),
    {
      name: '12 pairs sharing long edges through centres, corners off the grid',
      scene: offGridPairs(1401, 12, W, H).scene,
    },
  ];
  const results = cases.map(({ name, scene: s }) => {
    loadHardCase(runner, s, {});
    const yours = cover(runner, true, s),
      reference = cover(runner, false, s);
    let twice = 0,
      gaps = 0,
      differing = 0,
      owned = 0;
    for (let p = 0; p < yours.counts.length; p++) {
      if (yours.counts[p] > Math.max(1, reference.counts[p])) twice++;
      if (yours.counts[p] === 0 && reference.counts[p] > 0) gaps++;
      if (yours.counts[p] !== reference.counts[p]) differing++;
      else if (yours.owners[p] !== reference.owners[p]) owned++;
    }
    const picture = pictureFinding(
      name,
      s.width,
      s.height,
      countPicture(yours.counts),
      countPicture(reference.counts),
      0,
    );
    const detail = coverDetail(twice, gaps, differing, owned, yours.outside);
    const pass = differing === 0 && owned === 0;
    return {
      name,
      finding: {
        ...picture,
        pass,
        detail,
        numbers: {
          twice,
          gaps,
          differing: differing + owned,
          owned,
          outside: yours.outside,
          pixels: yours.counts.length,
        },
      },
    };
  });
  return worstCase(
    `how many triangles cover each pixel and which one last, every triangle of ${results.length} meshes drawn alone by your stage, against the reference's (the pictures: the counts, grey once, red more than once)`,
    results,
  );
}

/** Triangles reaching past each side of a 96x64 framebuffer, in front of one over all of it. */
function acrossTheEdges(runner: LabRunner): Finding {
  const flat = (z: number, ...xy: number[]): Tri => [0, 1, 2].flatMap((k) => [xy[2 * k], xy[2 * k + 1], z]);
  const tris: Tri[] = [
    flat(-2, -300.5, -200.25, 400.75, -150.5, 20.25, 500.5),
    flat(1, -40.25, 6.5, 30.75, 18.25, 2.5, 44.5),
    flat(1, 70.5, 8.25, 150.75, 24.5, 88.25, 58.5),
    flat(1, 28.5, -60.5, 60.25, 14.5, 18.75, 10.25),
    flat(1, 44.5, 40.25, 66.75, 130.5, 30.25, 60.5),
  ];
  const colours = [
    [0.3, 0.3, 0.35],
    [0.9, 0.4, 0.3],
    [0.35, 0.8, 0.4],
    [0.35, 0.55, 0.95],
    [0.95, 0.8, 0.3],
  ];
  loadTriangles(runner, tris, { raster: 'halfspace', zbuffer: true }, colours);
  const yours = runner.run(true, 'raster'),
    reference = runner.run(false, 'raster');
  return pictureFinding(
    `your picture of 4 triangles reaching past the sides of a ${W}x${H} framebuffer, in front of one over all of it, against the reference's`,
    W,
    H,
    yours.pixels,
    reference.pixels,
    0,
  );
}

export default defineLab({
  number: 14,
  title: 'Robustness',
  summary:
    'The raster stage made exact: integer edge functions on the 24.8 corners, the top-left rule, the box clamped; every hard case to the pixel.',
  scene,
  view,
  stages: ['raster'],
  checks: [
    samePictures(
      'subpixel',
      'Subpixel triangles and slivers',
      'scenes of subpixel triangles and slivers of aspect 10⁶',
      () => [
        { name: '1,500 subpixel triangles and 100 slivers', scene: randomSubpixel(99) },
        { name: '3,000 small triangles and slivers in perspective', scene: perspectiveSubpixel(2024) },
        {
          name: 'the same, the z-buffer off and culling on',
          scene: perspectiveSubpixel(2024),
          options: { zbuffer: false, cull: true },
        },
      ],
    ),
    { id: 'shared-edges', title: 'Shared edges covered once', run: sharedEdges },
    { id: 'framebuffer-edges', title: 'Cut at the framebuffer', run: acrossTheEdges },
    samePictures(
      'far-off-screen',
      'Vertices far off the screen',
      'scenes with vertices up to 10⁷ pixels away (clipped to the guard band, 2¹⁴ pixels)',
      () => named(FAR_OFF_SCREEN),
    ),
    samePictures(
      'degenerate',
      'Degenerate triangles',
      'scenes of triangles with no area (repeated and collinear corners, edge-on planes): no pixels',
      () => [
        { name: 'on the screen', scene: DEGENERATE.screen },
        { name: 'in view space', scene: DEGENERATE.view },
      ],
    ),
    samePictures(
      'near-plane',
      'Through the near plane',
      'triangles that cross the near plane or lie behind the eye, clipped by the screen stage',
      () => [
        ...named(
          Object.fromEntries(
            Object.entries(NEAR_PLANE).map(([name, points]) => [name, viewScene({ points, indices: [0, 1, 2] })]),
          ),
        ),
        { name: 'all of them together', scene: nearPlaneTogether() },
      ],
    ),
    samePictures(
      'off-grid-edges',
      'Long edges through centres, corners off the grid',
      'scenes of pairs sharing a long edge through a line of centres, corners off the pixel grid and far off the screen, each triangle its own colour',
      () => [
        ...[
          [1402, 24, 480, 300],
          [1403, 16, 160, 120],
        ].map(([seed, pairs, w, h]) => ({ name: `${pairs} pairs at ${w}x${h}`, ...offGridPairs(seed, pairs, w, h) })),
      ],
    ),
    samePictures(
      'depth-order',
      'Coplanar and nearly coplanar',
      'pairs on one plane or 10⁻³ apart at distance 1,000',
      () => [
        ...Object.entries(COPLANAR).map(([name, c]) => ({ name: `coplanar, ${name}`, scene: c.scene })),
        { name: 'planes apart, the nearer drawn first', scene: planesApart(true) },
        { name: 'planes apart, the farther drawn first', scene: planesApart(false) },
      ],
    ),
    pictureCheck({
      id: 'picture',
      title: 'The picture',
      scene,
      t: 0.8,
      options: view,
      allowed: 0,
      compared: "the lab's teapots drawn by your raster stage against the reference's",
    }),
  ],
});
