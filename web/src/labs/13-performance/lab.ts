// Lab 13, Performance: a slow raster stage made fast with the error unchanged.
// The starter is right and slow (a point, arrays and closures per pixel,
// accessor calls); the checks ask for the same pictures as the reference's, to
// the pixel, and for a frame of the lab's scene, and one of small triangles where
// the work per triangle counts, each in at most 2.5 times the reference's frame
// time. The frame time is measured, so its numbers change from run to run: those
// checks are timed, and only their verdicts are repeatable (frame-time.ts).
import { between, pictureFinding, type Check, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import type { LabRunner } from '../lab-runner';
import { LAB_BACKGROUND, buildScene, poseScene, type LabScene } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { loadHardCase, worstCase } from '../hard-case-checks';
import { COPLANAR } from '../hard-case-scenes.js';
import { H, W, coplanarQuad, loadTriangles, offGridPairs, type Tri, TRIANGLE_COLOURS } from '../raster-checks';
import { ALLOWED_RATIO, frameTimeFinding, timeFrames } from './frame-time';

const scene: LabScene = {
  shape: 'teapot',
  objects: [
    { scale: [0.8, 0.8, 0.8], translate: [-0.95, 0, 0], spin: [0, 30, 0] },
    { scale: [0.8, 0.8, 0.8], translate: [0.95, 0, 0], spin: [20, -25, 0] },
  ],
};

const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 1.0, 3.3], target: [0, 0.35, 0] },
};

/** The frame the timed check and the picture check draw: the lab's teapots at 480x300. */
function setUp(runner: LabRunner): void {
  runner.set({ ...view, width: 480, height: 300, background: LAB_BACKGROUND, debug: 'none' });
  buildScene(runner.core, scene);
  poseScene(runner.core, scene, 0.8);
}

// ---- the frame time ----------------------------------------------------------

function frameTime(runner: LabRunner): Finding {
  setUp(runner);
  return frameTimeFinding(timeFrames(runner, ALLOWED_RATIO), ALLOWED_RATIO, "the lab's teapots at 480x300");
}

/**
 * Seeded triangles a few pixels across, scattered over a 96x64 frame: the work is
 * in proportion to their boxes, some 40 pixels each, and a stage that tests every
 * centre of the frame per triangle does 150 times that.
 */
function smallTriangles(): Tri[] {
  const random = seeded(1303);
  return Array.from({ length: 200 }, () => {
    const cx = between(random, 4, W - 4),
      cy = between(random, 4, H - 4),
      z = between(random, -3, 3);
    return [0, 1, 2].flatMap((k) => {
      const a = (2 * Math.PI * k) / 3 + between(random, -0.5, 0.5),
        r = between(random, 2, 5);
      return [cx + r * Math.cos(a), cy + r * Math.sin(a), z];
    });
  });
}

function smallTrianglesTime(runner: LabRunner): Finding {
  loadTriangles(runner, smallTriangles(), { raster: 'halfspace', zbuffer: true });
  return frameTimeFinding(timeFrames(runner, ALLOWED_RATIO), ALLOWED_RATIO, `200 seeded small triangles at ${W}x${H}`);
}

// ---- the pictures ------------------------------------------------------------

/**
 * A fan of eight triangles about a pixel centre, corners on pixel centres so that
 * many centres lie on the shared edges, at alternating depths: the top-left rule
 * decides who owns those centres, the z-buffer then who wins them.
 */
function fan(): Tri[] {
  const cx = 47.5,
    cy = 31.5,
    r = 28;
  const rim = [
    [0, -1],
    [1, -1],
    [1, 0],
    [1, 1],
    [0, 1],
    [-1, 1],
    [-1, 0],
    [-1, -1],
  ].map(([u, v]) => [cx + r * u, cy + r * v]);
  return rim.map((p, k) => {
    const q = rim[(k + 1) % rim.length],
      z = k % 2 ? 1 : -1;
    return [cx, cy, z, p[0], p[1], z, q[0], q[1], z];
  });
}

/** The student's picture of what is loaded against the reference's, to the pixel. */
function samePicture(runner: LabRunner, compared: string): Finding {
  const yours = runner.run(true, 'raster'),
    reference = runner.run(false, 'raster');
  return pictureFinding(compared, yours.width, yours.height, yours.pixels, reference.pixels, 0);
}

/** Pairs sharing an edge through centres, corners off the grid (raster-checks.ts), drawn with the z-buffer. */
function pairsPicture(runner: LabRunner, seed: number, pairs: number, w: number, h: number): Finding {
  const { scene: s, colours } = offGridPairs(seed, pairs, w, h);
  loadHardCase(runner, s, { zbuffer: true }, colours);
  return samePicture(
    runner,
    `your picture of ${pairs} pairs of triangles sharing an edge through pixel centres, corners off the pixel grid, at ${w}x${h}, against the reference's`,
  );
}

/** Triangles given in pixels, each its own colour, drawn with the z-buffer: the student's picture against the reference's. */
function trianglesPicture(runner: LabRunner, tris: Tri[], compared: string): Finding {
  loadTriangles(
    runner,
    tris,
    { raster: 'halfspace', zbuffer: true },
    tris.map((_, k) => TRIANGLE_COLOURS[k % TRIANGLE_COLOURS.length]),
  );
  return samePicture(runner, compared);
}

function sharedEdges(runner: LabRunner): Finding {
  const results = [
    {
      name: 'the fan',
      finding: trianglesPicture(
        runner,
        fan(),
        `8 triangles in a fan, corners on pixel centres, at alternating depths (${W}x${H})`,
      ),
    },
    { name: 'the pairs', finding: pairsPicture(runner, 1301, 12, W, H) },
    {
      name: 'the coplanar quad',
      finding: trianglesPicture(
        runner,
        coplanarQuad(),
        `a quad and a triangle on one tilted plane, drawn after it (${W}x${H})`,
      ),
    },
  ];
  return worstCase(
    `your pictures of a fan with corners on pixel centres, of 12 pairs sharing edges through centres with corners off the grid, and of a triangle on the plane of a quad, drawn after it, ${W}x${H}, against the reference's, to the pixel`,
    results,
  );
}

/** Pairs on one plane that overlap, drawn in turn: the first drawn keeps every tie, if the depth is the reference's to the last bit. */
function ties(runner: LabRunner): Finding {
  const results = Object.entries(COPLANAR).map(([name, c]) => {
    loadHardCase(runner, c.scene, { zbuffer: true });
    return { name, finding: samePicture(runner, name) };
  });
  return worstCase(
    `your pictures of ${results.length} pairs of overlapping triangles on one plane (hard-case-scenes.js) against the reference's, to the pixel`,
    results,
  );
}

/** Pairs far from the origin, where the edge form's C is some 2^34 and a float keeps 24 bits of it. */
function farFromTheOrigin(runner: LabRunner): Finding {
  return pairsPicture(runner, 1302, 24, 480, 300);
}

function picture(runner: LabRunner): Finding {
  setUp(runner);
  const yours = runner.run(true, 'raster'),
    reference = runner.run(false, 'raster');
  return pictureFinding(
    "the lab's teapots at 480x300 drawn by your raster stage against the reference's, to the pixel",
    yours.width,
    yours.height,
    yours.pixels,
    reference.pixels,
    0,
  );
}

const checks: Check[] = [
  { id: 'shared-edges', title: 'Shared edges, to the pixel', run: sharedEdges },
  { id: 'far-from-the-origin', title: 'Edges far from the origin, to the pixel', run: farFromTheOrigin },
  { id: 'ties', title: 'Ties on one plane, to the pixel', run: ties },
  { id: 'picture', title: 'The picture, to the pixel', run: picture },
  {
    id: 'frame-time',
    title: `A frame in at most ${ALLOWED_RATIO}\u00d7 the reference's time`,
    run: frameTime,
    timed: true,
  },
  {
    id: 'small-triangles',
    title: `Small triangles in at most ${ALLOWED_RATIO}\u00d7 the reference's time`,
    run: smallTrianglesTime,
    timed: true,
  },
];

export default defineLab({
  number: 13,
  title: 'Performance',
  summary:
    'A slow raster stage made fast with the error unchanged: the profiler read, the allocation taken out of the pixel loop, the edge functions stepped.',
  scene,
  view,
  stages: ['raster'],
  checks,
});
