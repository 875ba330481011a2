// Lab 2, Shapes (the paper's A2): the cube, the cylinder, the cone and the sphere,
// made in object space with their normals. The student writes functions that
// return meshes, beside an object stage that moves nothing; the checks call them
// for seeded numbers of segments and hold each mesh against the module's own.
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import type { LabScene } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import type { StudentShapes } from '../page/student-shapes';
import {
  closed,
  counts,
  meshCheck,
  normals,
  outward,
  samePoints,
  shapesPictureCheck,
  type Case,
  type ShapeName,
} from './shape-checks';

// The module's sphere, flat-shaded so that its facets show, turning in the world
// (the object stage here moves nothing): its rows and poles are what the
// student's must match. After a Run the page shows the student's four instead.
const scene: LabScene = {
  shape: 'sphere',
  objects: [{ world: { rotate: [20, 0, 0] }, orbit: [0, 24, 0] }],
};

/** After a Run, the picture shows the student's own four shapes. */
const shapes: StudentShapes = {
  stage: 'object',
  calls: [
    { name: 'cube', args: [] },
    { name: 'cylinder', args: [24] },
    { name: 'cone', args: [24] },
    { name: 'sphere', args: [16] },
  ],
  camera: { eye: [0, 3.6, 7.4], target: [0, -0.2, 0] },
};

const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 1.2, 4.4], target: [0, 0, 0] },
};

const CURVED: ShapeName[] = ['cylinder', 'cone', 'sphere'];

/** The cube, and each curved shape at its coarsest (3 segments) and at two seeded counts from 4 to 40. */
function cases(seed: number): Case[] {
  const random = seeded(seed);
  const some = () => 4 + Math.floor(37 * random());
  return [
    { shape: 'cube' },
    ...CURVED.flatMap((shape) => [3, some(), some()].map((segments) => ({ shape, segments }))),
  ];
}

const CASES = cases(202);
const CAMERA: Options = {
  camera: { eye: [2.6, 2, 3.8], target: [0, 0, 0], up: [0, 1, 0], fovY: 45, near: 0.5, far: 20 },
};
const ONE_EACH: [Case, Case, Case, Case] = [
  { shape: 'cube' },
  { shape: 'cylinder', segments: 7 },
  { shape: 'cone', segments: 9 },
  { shape: 'sphere', segments: 12 },
];
// The curved shapes only: a cube's face may be split along either diagonal (any s and
// t with s x t = n will do), and Gouraud shading under a point light shows which.
const CURVED_SHADED: [Case, Case, Case, Case] = [
  { shape: 'cylinder', segments: 7 },
  { shape: 'cone', segments: 9 },
  { shape: 'sphere', segments: 12 },
  { shape: 'cone', segments: 24 },
];

export default defineLab({
  number: 2,
  title: 'Shapes',
  paper: 'A2',
  summary: 'Cube, cylinder, cone and sphere in object space, with normals: closed, wound outward, counted.',
  scene,
  view,
  shapes,
  stages: ['object'],
  checks: [
    meshCheck({
      id: 'counts',
      title: 'Vertex and triangle counts',
      cases: CASES,
      verdict: counts,
      compared: 'how many vertices and triangles your shapes have against the reference\u2019s',
      passed: 'every shape has the reference\u2019s counts',
    }),
    meshCheck({
      id: 'vertices',
      title: 'Vertices on the surface',
      cases: CASES,
      verdict: samePoints,
      compared: 'where your vertices are against where the reference\u2019s are, in any order',
      passed: 'every vertex of yours is at one of the reference\u2019s, and every one of its at one of yours',
    }),
    meshCheck({
      id: 'closed',
      title: 'Closed and consistently wound',
      cases: CASES,
      verdict: closed,
      compared: 'each directed edge of your shapes (vertices at the same point welded): used once, its reverse once',
      passed: 'every edge has one triangle on each side, wound against each other',
    }),
    meshCheck({
      id: 'outward',
      title: 'Triangles facing out',
      cases: CASES,
      verdict: outward,
      compared: 'the winding of each triangle of your shapes: counter-clockwise seen from outside',
      passed: 'every triangle faces out',
    }),
    meshCheck({
      id: 'normals',
      title: 'Outward unit normals',
      cases: CASES,
      verdict: normals,
      compared: 'each vertex normal of your shapes: unit length and the reference\u2019s normal at that point',
      passed: 'every normal is a unit vector and the surface\u2019s own',
    }),
    shapesPictureCheck({
      id: 'silhouettes',
      title: 'Silhouettes against the reference',
      cases: ONE_EACH,
      size: 120,
      allowed: 6,
      looks: 'silhouette',
      view: CAMERA,
    }),
    shapesPictureCheck({
      id: 'shading',
      title: 'Shaded like the reference',
      cases: CURVED_SHADED,
      size: 80,
      allowed: 6,
      looks: 'shading',
      view: CAMERA,
    }),
  ],
});
