// Lab 13, Performance: a slow raster stage made fast with the error unchanged.
// The starter is right and slow (a point, arrays and closures per pixel,
// accessor calls); the checks ask for the same pictures as the reference's, to
// the pixel, and for a frame of the lab's scene in at most 2.5 times the
// reference's frame time. The frame time is measured, so its numbers change from
// run to run: the check is timed, and only its pass or fail is repeatable.
import { pictureFinding, show, type Check, type Finding, type LabChecks } from '../../engine/lab-check';
import type { LabRunner } from '../../engine/lab-runner';
import { buildScene, poseScene, type LabScene } from '../../engine/lab-scene';
import type { SetOptions } from '../../engine/protocol';
import { H, W, loadTriangles, type Tri } from '../raster-checks';

export const scene: LabScene = {
  shape: 'teapot',
  objects: [
    { scale: [0.8, 0.8, 0.8], translate: [-0.95, 0, 0], spin: [0, 30, 0] },
    { scale: [0.8, 0.8, 0.8], translate: [0.95, 0, 0], spin: [20, -25, 0] },
  ],
};

export const view: SetOptions = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 1.0, 3.3], target: [0, 0.35, 0] },
};

/** The frame the timed check and the picture check draw: the lab's teapots at 480x300. */
function setUp(runner: LabRunner): void {
  runner.set({ ...view, width: 480, height: 300, background: [20, 23, 29], debug: 'none' });
  buildScene(runner.core, scene);
  poseScene(runner.core, scene, 0.8);
}

// ---- the frame time ----------------------------------------------------------

export const ALLOWED_RATIO = 2.5;
// Frames before timing (the JIT compiles the stage in the first few), then pairs
// of frames, the student's and the reference's in turns, so that a change in the
// machine's speed falls on both alike: at least MIN_PAIRS, more while the budget
// lasts, so that a very slow stage ends the check in a few seconds.
const WARM_UP = 3, MIN_PAIRS = 7, MAX_PAIRS = 45, BUDGET_MS = 1500;

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b), m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

function p95(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.ceil(0.95 * s.length) - 1)];
}

/** One frame's stages, object to raster, timed: not the copy of the frame the runner makes after them. */
function timeFrame(runner: LabRunner, student: boolean): number {
  const start = performance.now();
  let end = start;
  runner.run(student, 'raster', { after: 'raster', edit: () => (end = performance.now()) });
  return end - start;
}

function frameTime(runner: LabRunner): Finding {
  setUp(runner);
  for (let k = 0; k < WARM_UP; k++) timeFrame(runner, true), timeFrame(runner, false);
  const yours: number[] = [], reference: number[] = [];
  const started = performance.now();
  while (yours.length < MAX_PAIRS && (yours.length < MIN_PAIRS || performance.now() - started < BUDGET_MS)) {
    yours.push(timeFrame(runner, true));
    reference.push(timeFrame(runner, false));
  }
  const mine = median(yours), theirs = median(reference), ratio = mine / theirs;
  const pass = ratio <= ALLOWED_RATIO;
  const compared = `the median time of a frame of the lab's teapots at 480x300 with your raster stage against the reference's, ${yours.length} frames each, in turns, after ${WARM_UP} to warm up`;
  const detail = `your frame ${show(mine)} ms (95th percentile ${show(p95(yours))} ms), the reference's ${show(theirs)} ms: ${show(ratio)} times as long (allowed ${ALLOWED_RATIO})`;
  return { pass, compared, detail, numbers: { yours: mine, yoursP95: p95(yours), reference: theirs, ratio, allowed: ALLOWED_RATIO, frames: yours.length } };
}

// ---- the pictures ------------------------------------------------------------

/**
 * A fan of eight triangles about a pixel centre, corners on pixel centres so that
 * many centres lie on the shared edges, at alternating depths: the top-left rule
 * decides who owns those centres, the z-buffer then who wins them.
 */
function fan(): Tri[] {
  const cx = 47.5, cy = 31.5, r = 28;
  const rim = [[0, -1], [1, -1], [1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1]].map(([u, v]) => [cx + r * u, cy + r * v]);
  return rim.map((p, k) => {
    const q = rim[(k + 1) % rim.length], z = k % 2 ? 1 : -1;
    return [cx, cy, z, p[0], p[1], z, q[0], q[1], z];
  });
}

const FAN_COLOURS = [[0.9, 0.35, 0.3], [0.35, 0.8, 0.4], [0.35, 0.55, 0.95], [0.95, 0.8, 0.3]];

function sharedEdges(runner: LabRunner): Finding {
  loadTriangles(runner, fan(), { raster: 'halfspace', zbuffer: true }, fan().map((_, k) => FAN_COLOURS[k % FAN_COLOURS.length]));
  const yours = runner.run(true, 'raster'), reference = runner.run(false, 'raster');
  return pictureFinding(`your picture of 8 triangles in a fan, corners on pixel centres, at alternating depths, against the reference's (${W}x${H})`, W, H, yours.pixels, reference.pixels, 0);
}

function picture(runner: LabRunner): Finding {
  setUp(runner);
  const yours = runner.run(true, 'raster'), reference = runner.run(false, 'raster');
  return pictureFinding("the lab's teapots at 480x300 drawn by your raster stage against the reference's, to the pixel", yours.width, yours.height, yours.pixels, reference.pixels, 0);
}

const checks: Check[] = [
  { id: 'shared-edges', title: 'Shared edges, to the pixel', run: sharedEdges },
  { id: 'picture', title: 'The picture, to the pixel', run: picture },
  { id: 'frame-time', title: `A frame in at most ${ALLOWED_RATIO}\u00d7 the reference's time`, run: frameTime, timed: true },
];

export const lab: LabChecks = { number: 13, stages: ['raster'], checks };
