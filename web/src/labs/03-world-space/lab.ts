// Lab 3, World space (the paper's A3): the world stage. Cubes turn in place (the
// object stage's rotation, the reference's here) while the world stage carries them
// around the scene's origin: the two rotations, told apart.
import { between } from '../lab-check';
import { defineLab } from '../define-lab';
import type { LabScene, Pose, Vec3 } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { pictureCheck } from '../scene-checks';
import { angle, poses, probeCheck, sceneCheck, vec, vec3 } from '../transform-checks';

const scene: LabScene = {
  shape: 'cube',
  objects: [
    { scale: [0.55, 0.55, 0.55], spin: [0, 40, 0] },
    { scale: [0.3, 0.3, 0.3], spin: [0, 0, 120], translate: [2.2, 0, 0], orbit: [0, 45, 0] },
    { scale: [0.25, 0.25, 0.25], spin: [90, 0, 0], translate: [0, 0, 3.2], orbit: [0, -30, 0] },
    { scale: [0.2, 0.35, 0.2], translate: [0, 1.6, 0], orbit: [60, 0, 25] },
  ],
};

const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 3.1, 5.4], target: [0, 0, 0] },
};

const offset = (random: () => number): Vec3 => vec3(() => between(random, -3, 3));
const world = (p: Pose) => `world rotate ${vec(p.worldRotate)}, translate ${vec(p.worldTranslate)}`;
const both = (p: Pose) =>
  `object scale ${vec(p.scale)}, rotate ${vec(p.rotate)}, translate ${vec(p.translate)}; ${world(p)}`;

export default defineLab({
  number: 3,
  title: 'World space',
  paper: 'A3',
  summary: 'The world stage: each object placed in the scene, turned about the origin and moved, normals and all.',
  scene,
  view,
  stages: ['world'],
  // The reference's world matrix is the answer: the checks give the stage NaN in its place.
  hide: (frame) => {
    for (const o of frame.objects) o.worldMatrix.fill(NaN);
  },
  checks: [
    probeCheck({
      id: 'rotation',
      title: 'World rotation about x, then y, then z',
      stage: 'world',
      varies: 'world rotations about all three axes',
      poses: poses(301, (r) => ({ worldRotate: vec3(() => angle(r)) })),
      describe: world,
    }),
    probeCheck({
      id: 'translation',
      title: 'World translation',
      stage: 'world',
      varies: 'world translations',
      poses: poses(302, (r) => ({ worldTranslate: offset(r) })),
      describe: world,
    }),
    probeCheck({
      id: 'rotate-then-translate',
      title: 'Rotate, then translate',
      stage: 'world',
      varies: 'world rotation and translation together',
      poses: poses(303, (r) => ({ worldRotate: vec3(() => angle(r)), worldTranslate: offset(r) })),
      describe: world,
    }),
    probeCheck({
      id: 'about-the-origin',
      title: 'World rotation turns about the origin',
      stage: 'world',
      varies: 'objects moved off the origin by the object stage, then turned about the world y axis',
      poses: poses(304, (r) => ({ translate: offset(r), worldRotate: [0, angle(r), 0] })),
      describe: both,
    }),
    probeCheck({
      id: 'after-the-object-stage',
      title: 'Starts from where the object stage left each vertex',
      stage: 'world',
      varies: 'object and world transforms together',
      poses: poses(305, (r) => ({
        scale: vec3(() => between(r, 0.4, 2)),
        rotate: vec3(() => angle(r)),
        translate: offset(r),
        worldRotate: vec3(() => angle(r)),
        worldTranslate: offset(r),
      })),
      describe: both,
    }),
    probeCheck({
      id: 'normals',
      title: 'Normals turn with the object',
      stage: 'world',
      varies: 'world rotations, in Gouraud shading (which carries normals)',
      poses: poses(306, (r) => ({
        rotate: vec3(() => angle(r)),
        worldRotate: vec3(() => angle(r)),
        worldTranslate: offset(r),
      })),
      describe: both,
      stream: 'normals',
      options: { shading: 'gouraud' },
    }),
    probeCheck({
      id: 'tangents',
      title: 'Tangents turn with the object',
      stage: 'world',
      varies: 'world rotations, bump-mapped (which carries tangents)',
      poses: poses(307, (r) => ({
        rotate: vec3(() => angle(r)),
        worldRotate: vec3(() => angle(r)),
        worldTranslate: offset(r),
      })),
      describe: both,
      stream: 'tangents',
      options: { shading: 'bump' },
    }),
    sceneCheck({
      id: 'orbits',
      title: 'The cubes, frame by frame',
      stage: 'world',
      scene,
      times: [0, 0.5, 1.25, 2, 3.5, 6],
    }),
    // Bump mapping carries both directions a world stage turns: normals and tangents.
    sceneCheck({
      id: 'directions',
      title: 'Normals and tangents turn with the cubes',
      stage: 'world',
      scene,
      times: [0.3, 1.7, 4.1],
      streams: ['normals', 'tangents'],
      options: { shading: 'bump' },
    }),
    pictureCheck({ id: 'picture', title: 'The picture', stage: 'world', scene, t: 2.6, allowed: 12, options: view }),
    // Gouraud shading lights each vertex by its normal: a normal left unturned shows.
    pictureCheck({
      id: 'lighting',
      title: 'The picture, Gouraud shaded',
      stage: 'world',
      scene,
      t: 2.6,
      allowed: 12,
      options: { ...view, shading: 'gouraud', width: 160, height: 100 },
    }),
  ],
});
