// Lab 5, Perspective and cameras (the paper's A5): the screen stage's projection,
// perspective divide and viewport, and the orbit a mouse drag turns the camera by.
// A row of cubes runs away from the eye, so that perspective shows: equal cubes
// drawn smaller the farther they are, parallel edges meeting.
import { between } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import type { Hide } from '../lab-runner';
import type { LabScene, Vec3 } from '../../engine/lab-scene';
import type { CameraOptions, Options } from '../../engine/options';
import type { StudentDrag } from '../page/student-orbit';
import { pictureCheck } from '../scene-checks';
import { matrixCheck, orbitCheck, screenCheck, type Drag, type Shot } from './camera-checks';

const scene: LabScene = {
  shape: 'cube',
  objects: [0, 1, 2, 3, 4].map((i) => ({
    scale: [0.7, 0.7, 0.7] as Vec3,
    translate: [i % 2 ? 1.5 : -1.5, 0, -3 * i] as Vec3,
    spin: [0, 30 + 9 * i, 0] as Vec3,
  })),
};

const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 1.6, 5], target: [0, 0, -5] },
};

/** Dragging the picture turns the camera by the student's own orbit() once their screen stage runs. */
const drag: StudentDrag = { stage: 'screen', name: 'orbit' };

const T = 1.1; // the moment the checks pose the scene at

/** Seeded eyes in front of the row, aimed along it: every cube in front of the eye. */
function eyes(seed: number): CameraOptions[] {
  const random = seeded(seed);
  return Array.from({ length: 4 }, () => ({
    eye: [between(random, -3, 3), between(random, -1.5, 3), between(random, 4, 8)],
    target: [between(random, -1, 1), between(random, -0.5, 0.5), between(random, -8, -3)],
  }));
}

const square = (camera: CameraOptions): Shot => ({ width: 160, height: 160, camera });

const FOV: Shot[] = eyes(501).map((c, i) => square({ ...c, fovY: [20, 45, 75, 110][i] }));
const ASPECT: Shot[] = eyes(502).map((c, i) => ({
  camera: { ...c, fovY: 50 },
  ...[
    { width: 320, height: 120 },
    { width: 120, height: 320 },
    { width: 400, height: 250 },
    { width: 90, height: 200 },
  ][i],
}));
const CAMERAS: Shot[] = eyes(503).map((c, i) => ({ camera: { ...c, fovY: 35 + 10 * i }, width: 240, height: 150 }));
const MATRICES: Shot[] = eyes(504).map((c, i) => ({
  camera: { ...c, fovY: [30, 60, 90, 15][i], near: [0.1, 0.5, 1.5, 0.05][i], far: [50, 20, 100, 400][i] },
  ...[
    { width: 160, height: 160 },
    { width: 320, height: 180 },
    { width: 150, height: 300 },
    { width: 640, height: 400 },
  ][i],
}));

/** Four seeded drags of `count` moves each, from eyes (`from`: their offset from the target) round seeded targets. */
function drags(
  seed: number,
  count: number,
  move: (random: () => number) => [number, number],
  from?: (random: () => number) => Vec3,
): () => Drag[] {
  return () => {
    const random = seeded(seed);
    return Array.from({ length: 4 }, () => {
      const target: Vec3 = [between(random, -2, 2), between(random, -1, 1), between(random, -2, 2)];
      const offset = from
        ? from(random)
        : ([between(random, -4, 4), between(random, -2, 3), between(random, 2, 6)] as Vec3);
      return {
        from: { eye: [0, 1, 2].map((k) => target[k] + offset[k]) as Vec3, target },
        moves: Array.from({ length: count }, () => move(random)),
      };
    });
  };
}

const pixels = (random: () => number) => Math.round(between(random, -40, 40));
// Near a pole, pushed on past it: the orbit must stop at 89 degrees.
const nearPole = (random: () => number): Vec3 => [
  between(random, -0.3, 0.3),
  (random() < 0.5 ? -1 : 1) * 4,
  between(random, 0.2, 0.5),
];
// Every way: half the drags start near a pole, where moves up and down reach the stop.
const anywhere = (random: () => number): Vec3 =>
  random() < 0.5 ? nearPole(random) : [between(random, -4, 4), between(random, -2, 3), between(random, 2, 6)];

// The reference's matrix is the answer: the checks give the stage NaN in its place.
const hide: Hide = (frame) => frame.projMatrix.fill(NaN);

export default defineLab({
  number: 5,
  title: 'Perspective and cameras',
  paper: 'A5',
  summary:
    'The screen stage\u2019s projection, perspective divide and viewport, and the orbit a mouse drag turns the camera by.',
  scene,
  view,
  drag,
  stages: ['screen'],
  hide,
  checks: [
    matrixCheck({ id: 'matrix', title: 'The perspective matrix', scene, shots: MATRICES }),
    screenCheck({
      id: 'fov',
      title: 'The field of view',
      scene,
      t: T,
      shots: FOV,
      stream: 'xy',
      varies: 'fovY of 20, 45, 75 and 110 degrees on a square framebuffer',
      hide,
    }),
    screenCheck({
      id: 'aspect',
      title: 'The aspect ratio',
      scene,
      t: T,
      shots: ASPECT,
      stream: 'xy',
      varies: 'wide and tall framebuffers',
      hide,
    }),
    screenCheck({
      id: 'positions',
      title: 'Projected positions',
      scene,
      t: T,
      shots: CAMERAS,
      stream: 'xy',
      varies: 'seeded cameras',
      hide,
    }),
    screenCheck({
      id: 'depth',
      title: 'Depth and 1/w',
      scene,
      t: T,
      shots: CAMERAS,
      stream: 'depth',
      varies: 'seeded cameras',
      hide,
    }),
    orbitCheck({
      id: 'orbit-across',
      title: 'Dragging across turns about the up axis',
      varies: 'moves left and right',
      drags: drags(505, 4, (r) => [pixels(r), 0]),
    }),
    orbitCheck({
      id: 'orbit-up-down',
      title: 'Dragging up and down, stopping at the poles',
      varies: 'moves up and down, some past a pole',
      drags: drags(506, 4, (r) => [0, Math.sign(r() - 0.5) * Math.round(between(r, 20, 60))], nearPole),
    }),
    orbitCheck({
      id: 'orbit-drags',
      title: 'A drag, move by move',
      varies: 'drags of eight moves every way',
      drags: drags(507, 8, (r) => [pixels(r), pixels(r)], anywhere),
    }),
    // Textured, so that the picture shows 1/w as well: the raster stage interpolates by it.
    pictureCheck({
      id: 'picture',
      title: 'The picture, textured',
      stage: 'screen',
      scene,
      t: T,
      allowed: 12,
      options: { ...view, shading: 'textured' },
    }),
  ],
});
