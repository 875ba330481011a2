// What the texture labs' checks share (Labs 11 and 12): meshes given in view
// space under a camera at the origin, textures made from seeded texels, and
// pictures compared within a few levels of colour: a stage written in doubles
// and the reference in floats round a blend of texels differently in the last
// level, and pick the other texel where a sample falls within a float's step of
// a texel's edge, never more.
import { seeded } from './seeded.js';
import type { Edit, LabRunner } from './lab-runner';
import { LAB_BACKGROUND, IDENTITY, setPose } from '../engine/lab-scene';
import type { Options } from '../engine/options';

export type Point = [number, number, number];

/** A mesh in view space: the camera sits at the origin looking down -z. */
export interface ViewMesh {
  points: number[][];
  indices: number[];
  uvs: number[][];
  width: number;
  height: number;
  camera?: Options['camera'];
}

export const VIEW_CAMERA = { eye: [0, 0, 0], target: [0, 0, -1], up: [0, 1, 0], fovY: 60, near: 0.1, far: 100 };
/** Light that leaves the texel as it is: the view stage lights every vertex 1. */
export const UNLIT: Options = { material: { ambient: 1, diffuse: 0, specular: 0 } };
/** The scene's own material and lights (scene.cpp), for checks after one that changed them. */
export const LIT: Options = {
  material: { albedo: [0.8, 0.8, 0.8], ambient: 0.12, diffuse: 0.85, specular: 0.35, shininess: 32 },
  lights: [
    { kind: 'directional', direction: [-0.4, 0.7, 0.6], color: [0.9, 0.88, 0.82] },
    { kind: 'point', position: [3, 1, 4], color: [0.35, 0.38, 0.45] },
  ],
};
/** The page's background; no texel of uTexture has its blue (theirs is 0). */

/** Loads a mesh where it is given and sets its target and camera. */
export function loadViewMesh(runner: LabRunner, mesh: ViewMesh, options: Options): void {
  const flat = (a: number[][]) => new Float32Array(a.flat());
  runner.core.loadMesh({ positions: flat(mesh.points), indices: new Uint32Array(mesh.indices), uvs: flat(mesh.uvs) });
  setPose(runner.core, 0, IDENTITY); // loading centred the mesh: put it back where it was given
  runner.set({
    width: mesh.width,
    height: mesh.height,
    cull: false,
    zbuffer: true,
    debug: 'none',
    raster: 'halfspace',
    background: LAB_BACKGROUND,
    camera: { ...VIEW_CAMERA, ...mesh.camera },
    ...options,
  });
}

/** A quad a, b, c, d (counter-clockwise) as two triangles, with the uv of each corner. */
export function quad(corners: Point[], uvs: number[][], width = 120, height = 90): ViewMesh {
  return { points: corners, indices: [0, 1, 2, 0, 2, 3], uvs, width, height };
}

/** A texture of n x m seeded colours, every texel unlike its neighbours. */
export function seededTexture(runner: LabRunner, seed: number, n: number, m = n): void {
  const random = seeded(seed);
  const rgba = new Uint8Array(4 * n * m);
  for (let k = 0; k < n * m; k++)
    rgba.set(
      [40 + Math.floor(random() * 216), 40 + Math.floor(random() * 216), 40 + Math.floor(random() * 216), 255],
      4 * k,
    );
  runner.core.setTexture(rgba, n, m);
}

/** A 4096 x 1 texture whose texel i reads back as i = r + 256 g: the picture shows u. */
export function uTexture(runner: LabRunner): void {
  const rgba = new Uint8Array(4096 * 4);
  for (let i = 0; i < 4096; i++) rgba.set([i & 255, i >> 8, 0, 255], 4 * i);
  runner.core.setTexture(rgba, 4096, 1);
}

/** Whether pixel p shows the background. */
export function isBackground(rgba: Uint8ClampedArray, p: number): boolean {
  return (
    rgba[4 * p] === LAB_BACKGROUND[0] && rgba[4 * p + 1] === LAB_BACKGROUND[1] && rgba[4 * p + 2] === LAB_BACKGROUND[2]
  );
}

/** The texel number per pixel of a uTexture picture, -1 on the background. */
export function texelNumbers(rgba: Uint8ClampedArray): Int32Array {
  return Int32Array.from({ length: rgba.length / 4 }, (_, p) =>
    isBackground(rgba, p) ? -1 : rgba[4 * p] + 256 * rgba[4 * p + 1],
  );
}

/** The student's picture and the reference's, after the raster stage. */
export function drawBoth(runner: LabRunner, edit?: Edit): { yours: Uint8ClampedArray; reference: Uint8ClampedArray } {
  return { yours: runner.run(true, 'raster', edit).pixels, reference: runner.run(false, 'raster', edit).pixels };
}

/** "(12, 7)": pixel p of a w-wide picture. */
export function pixelName(p: number, width: number): string {
  return `pixel (${p % width}, ${Math.floor(p / width)})`;
}
