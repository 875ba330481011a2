// The labs as the pages show them: the course's fourteen, in order; for each one
// built here its text, starter code, scene and view (its figures are found by
// name in its folder). The checks are in checks.ts: the check thread loads those,
// not these.
import type { StageName } from '../engine/core';
import type { SetOptions } from '../engine/protocol';
import type { LabScene } from '../engine/lab-scene';
import type { StudentDrag } from './page/student-orbit';
import type { StudentShapes } from './page/student-shapes';
import * as lab01 from './01-transformations/lab';
import lab01Text from './01-transformations/instructions.md?raw';
import lab01Starter from './01-transformations/starter.js?raw';
import * as lab02 from './02-shapes/lab';
import lab02Text from './02-shapes/instructions.md?raw';
import lab02Starter from './02-shapes/starter.js?raw';
import * as lab03 from './03-world-space/lab';
import lab03Text from './03-world-space/instructions.md?raw';
import lab03Starter from './03-world-space/starter.js?raw';
import * as lab04 from './04-view-space/lab';
import lab04Text from './04-view-space/instructions.md?raw';
import lab04Starter from './04-view-space/starter.js?raw';
import * as lab05 from './05-perspective-and-cameras/lab';
import lab05Text from './05-perspective-and-cameras/instructions.md?raw';
import lab05Starter from './05-perspective-and-cameras/starter.js?raw';
import * as lab06 from './06-triangle-rasterization/lab';
import lab06Text from './06-triangle-rasterization/instructions.md?raw';
import lab06Starter from './06-triangle-rasterization/starter.js?raw';
import * as lab07 from './07-z-buffer/lab';
import lab07Text from './07-z-buffer/instructions.md?raw';
import lab07Starter from './07-z-buffer/starter.js?raw';
import * as lab08 from './08-gouraud-shading/lab';
import lab08Text from './08-gouraud-shading/instructions.md?raw';
import lab08Starter from './08-gouraud-shading/starter.js?raw';
import * as lab09 from './09-clipping/lab';
import lab09Text from './09-clipping/instructions.md?raw';
import lab09Starter from './09-clipping/starter.js?raw';
import * as lab10 from './10-phong-shading/lab';
import lab10Text from './10-phong-shading/instructions.md?raw';
import lab10Starter from './10-phong-shading/starter.js?raw';
import * as lab11 from './11-texture-mapping/lab';
import lab11Text from './11-texture-mapping/instructions.md?raw';
import lab11Starter from './11-texture-mapping/starter.js?raw';
import * as lab12 from './12-bump-mapping/lab';
import lab12Text from './12-bump-mapping/instructions.md?raw';
import lab12Starter from './12-bump-mapping/starter.js?raw';
import * as lab13 from './13-performance/lab';
import lab13Text from './13-performance/instructions.md?raw';
import lab13Starter from './13-performance/starter.js?raw';
import * as lab14 from './14-robustness/lab';
import lab14Text from './14-robustness/instructions.md?raw';
import lab14Starter from './14-robustness/starter.js?raw';

export interface BuiltLab {
  number: number;
  slug: string;
  title: string;
  /** The paper's assignment it follows, if any. */
  paper?: string;
  summary: string;
  /** The stages the student writes (the tabs the lab opens on). */
  stages: readonly StageName[];
  instructions: string;
  starters: Partial<Record<StageName, string>>;
  scene: LabScene;
  view: SetOptions;
  /** A function of the student's that turns the camera when the picture is dragged. */
  drag?: StudentDrag;
  /** The student's shapes, shown in the picture after a Run. */
  shapes?: StudentShapes;
}

export interface PlannedLab {
  number: number;
  title: string;
  paper?: string;
  summary: string;
}

export const BUILT: readonly BuiltLab[] = [
  {
    number: 1, slug: 'transformations', title: 'Transformations', paper: 'A1',
    summary: 'Scale, rotation about x, y and z, translation: the matrices, and the object stage that applies them.',
    stages: ['object'], instructions: lab01Text, starters: { object: lab01Starter }, scene: lab01.scene, view: lab01.view,
  },
  {
    number: 2, slug: 'shapes', title: 'Shapes', paper: 'A2',
    summary: 'Cube, cylinder, cone and sphere in object space, with normals: closed, wound outward, counted.',
    stages: ['object'], instructions: lab02Text, starters: { object: lab02Starter }, scene: lab02.scene, view: lab02.view,
    shapes: lab02.shapes,
  },
  {
    number: 3, slug: 'world-space', title: 'World space', paper: 'A3',
    summary: 'The world stage: each object placed in the scene, turned about the origin and moved, normals and all.',
    stages: ['world'], instructions: lab03Text, starters: { world: lab03Starter }, scene: lab03.scene, view: lab03.view,
  },
  {
    number: 4, slug: 'view-space', title: 'View space', paper: 'A4',
    summary: 'The view stage: the camera transform, back-face culling, the painter\u2019s algorithm and flat shading.',
    stages: ['view'], instructions: lab04Text, starters: { view: lab04Starter }, scene: lab04.scene, view: lab04.view,
  },
  {
    number: 5, slug: 'perspective-and-cameras', title: 'Perspective and cameras', paper: 'A5',
    summary: 'The screen stage\u2019s projection, perspective divide and viewport, and the orbit a mouse drag turns the camera by.',
    stages: ['screen'], instructions: lab05Text, starters: { screen: lab05Starter }, scene: lab05.scene, view: lab05.view,
    drag: lab05.drag,
  },
  {
    number: 6, slug: 'triangle-rasterization', title: 'Triangle rasterization', paper: 'A6',
    summary: 'The raster stage as a DDA scanline rasterizer: pixel centres, the fill rule, spans cut at the framebuffer.',
    stages: ['raster'], instructions: lab06Text, starters: { raster: lab06Starter }, scene: lab06.scene, view: lab06.view,
  },
  {
    number: 7, slug: 'z-buffer', title: 'Z-buffer', paper: 'A7',
    summary: 'The depth test: window depth at every pixel, the nearest kept, ties to the first drawn.',
    stages: ['raster'], instructions: lab07Text, starters: { raster: lab07Starter }, scene: lab07.scene, view: lab07.view,
  },
  {
    number: 8, slug: 'gouraud-shading', title: 'Gouraud shading', paper: 'A8',
    summary: 'The view stage lights every vertex: normals averaged from the faces, the Phong model; the colours blended across each face.',
    stages: ['view'], instructions: lab08Text, starters: { view: lab08Starter }, scene: lab08.scene, view: lab08.view,
  },
  {
    number: 9, slug: 'clipping', title: 'Clipping', paper: 'A9',
    summary: 'The screen stage: Cohen-Sutherland outcodes to reject and sort, Sutherland-Hodgman to cut at the near plane and the guard band.',
    stages: ['screen'], instructions: lab09Text, starters: { screen: lab09Starter }, scene: lab09.scene, view: lab09.view,
  },
  {
    number: 10, slug: 'phong-shading', title: 'Phong shading',
    summary: 'The raster stage lights every pixel: normals blended perspective-correctly, made unit again, and the Phong model.',
    stages: ['raster'], instructions: lab10Text, starters: { raster: lab10Starter }, scene: lab10.scene, view: lab10.view,
  },
  {
    number: 11, slug: 'texture-mapping', title: 'Texture mapping',
    summary: 'The raster stage samples a texture: coordinates blended perspective-correctly, nearest and bilinear filtering, repeat and clamp.',
    stages: ['raster'], instructions: lab11Text, starters: { raster: lab11Starter }, scene: lab11.scene, view: lab11.view,
  },
  {
    number: 12, slug: 'bump-mapping', title: 'Bump mapping',
    summary: 'The raster stage tilts every pixel\u2019s normal by the slope of a height map, then lights it: relief on a flat surface.',
    stages: ['raster'], instructions: lab12Text, starters: { raster: lab12Starter }, scene: lab12.scene, view: lab12.view,
  },
  {
    number: 13, slug: 'performance', title: 'Performance',
    summary: 'A slow raster stage made fast with the error unchanged: the profiler read, the allocation taken out of the pixel loop, the edge functions stepped.',
    stages: ['raster'], instructions: lab13Text, starters: { raster: lab13Starter }, scene: lab13.scene, view: lab13.view,
  },
  {
    number: 14, slug: 'robustness', title: 'Robustness',
    summary: 'The raster stage made exact: integer edge functions on the 24.8 corners, the top-left rule, the box clamped; every hard case to the pixel.',
    stages: ['raster'], instructions: lab14Text, starters: { raster: lab14Starter }, scene: lab14.scene, view: lab14.view,
  },
];

/** The course's labs not built yet. */
export const PLANNED: readonly PlannedLab[] = [
];

/** "01-transformations": a lab's name in URLs and storage. */
export function labKey(lab: { number: number; slug: string }): string {
  return `${String(lab.number).padStart(2, '0')}-${lab.slug}`;
}

export function findLab(key: string): BuiltLab | undefined {
  return BUILT.find((lab) => labKey(lab) === key || String(lab.number) === key.replace(/^0+/, ''));
}
