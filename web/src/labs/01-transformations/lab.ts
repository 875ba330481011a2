// Lab 1, Transformations (the paper's A1): the object stage, written by the
// student from the matrices up. Four tetrahedra move in wireframe, drawn by the
// Canvas 2D raster: one grows and shrinks, one glides, one spins, one tumbles.
import { between } from '../lab-check';
import { defineLab } from '../define-lab';
import type { LabScene, Vec3 } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { pictureCheck } from '../scene-checks';
import { angle, poses, probeCheck, sceneCheck, vec, vec3 } from '../transform-checks';

const scene: LabScene = {
  shape: 'tetrahedron',
  objects: [
    { translate: [-2.4, 0, 0], pulse: { amount: 0.45, period: 2.5 } },
    { translate: [-0.8, 0, 0], scale: [0.6, 0.6, 0.6], glide: { offset: [0, 1.1, 0], period: 3 } },
    { translate: [0.8, 0, 0], spin: [0, 90, 0] },
    { translate: [2.4, 0, 0], scale: [0.7, 1.2, 0.7], spin: [70, 0, 40] },
  ],
};

const view: Options = {
  shading: 'wireframe',
  raster: 'canvas2d',
  camera: { eye: [0, 1.6, 7.5], target: [0, 0, 0] },
};

// Uneven, sometimes mirrored, never flat.
const factor = (random: () => number) => (random() < 0.25 ? -1 : 1) * between(random, 0.3, 2.5);

const about = (axis: 0 | 1 | 2) => (random: () => number) => {
  const rotate: Vec3 = [0, 0, 0];
  rotate[axis] = angle(random);
  return { rotate };
};

export default defineLab({
  number: 1,
  title: 'Transformations',
  paper: 'A1',
  summary: 'Scale, rotation about x, y and z, translation: the matrices, and the object stage that applies them.',
  scene,
  view,
  stages: ['object'],
  // The reference's matrix is the answer: the checks give the stage NaN in its place.
  hide: (frame) => {
    for (const o of frame.objects) o.objectMatrix.fill(NaN);
  },
  checks: [
    probeCheck({
      id: 'scale',
      title: 'Scaling',
      stage: 'object',
      varies: 'uneven and mirrored scales',
      poses: poses(101, (r) => ({ scale: vec3(() => factor(r)) })),
      describe: (p) => `scale ${vec(p.scale)}`,
    }),
    probeCheck({
      id: 'rotate-x',
      title: 'Rotation about x',
      stage: 'object',
      varies: 'angles about the x axis',
      poses: poses(102, about(0)),
      describe: (p) => `rotate ${vec(p.rotate)}`,
    }),
    probeCheck({
      id: 'rotate-y',
      title: 'Rotation about y',
      stage: 'object',
      varies: 'angles about the y axis',
      poses: poses(103, about(1)),
      describe: (p) => `rotate ${vec(p.rotate)}`,
    }),
    probeCheck({
      id: 'rotate-z',
      title: 'Rotation about z',
      stage: 'object',
      varies: 'angles about the z axis',
      poses: poses(104, about(2)),
      describe: (p) => `rotate ${vec(p.rotate)}`,
    }),
    probeCheck({
      id: 'translate',
      title: 'Translation',
      stage: 'object',
      varies: 'translations',
      poses: poses(105, (r) => ({ translate: vec3(() => between(r, -3, 3)) })),
      describe: (p) => `translate ${vec(p.translate)}`,
    }),
    probeCheck({
      id: 'rotation-order',
      title: 'Rotations in order: x, then y, then z',
      stage: 'object',
      varies: 'rotations about all three axes at once',
      poses: poses(106, (r) => ({ rotate: vec3(() => angle(r)) })),
      describe: (p) => `rotate ${vec(p.rotate)}`,
    }),
    probeCheck({
      id: 'composition',
      title: 'Scale, then rotate, then translate',
      stage: 'object',
      varies: 'scale, rotation and translation together',
      poses: poses(107, (r) => ({
        scale: vec3(() => factor(r)),
        rotate: vec3(() => angle(r)),
        translate: vec3(() => between(r, -3, 3)),
      })),
      describe: (p) => `scale ${vec(p.scale)}, rotate ${vec(p.rotate)}, translate ${vec(p.translate)}`,
    }),
    sceneCheck({
      id: 'animation',
      title: 'The tetrahedra, frame by frame',
      stage: 'object',
      scene,
      times: [0, 0.4, 0.9, 1.3, 2.1, 3.7],
    }),
    pictureCheck({
      id: 'picture',
      title: 'The picture',
      stage: 'object',
      scene,
      t: 1.7,
      allowed: 12,
      options: { shading: 'flat', raster: 'halfspace', zbuffer: true, cull: true, camera: view.camera },
    }),
  ],
});
