// Lab 11, Texture mapping: the raster stage looks up a texture at every pixel.
// Texture coordinates interpolated perspective-correctly, the texture sampled
// nearest or bilinear, coordinates outside [0, 1] wrapped by repeat or clamp.
import { compareNumbers, numbersFinding, type Finding, type LabChecks } from '../../engine/lab-check';
import type { LabRunner } from '../../engine/lab-runner';
import type { LabScene } from '../../engine/lab-scene';
import type { SetOptions } from '../../engine/protocol';
import { grazingPlane, shiftedQuad } from '../hard-case-scenes.js';
import { drawScene } from '../scene-checks';
import { LIT, UNLIT, closePicturesFinding, drawBoth, loadViewMesh, picture, pixelName, quad, seededTexture, texelNumbers, uTexture, type ViewMesh } from '../texture-checks';

export const scene: LabScene = {
  shape: 'cube',
  objects: [{ scale: [0.9, 0.9, 0.9], spin: [12, 20, 0] }],
};

export const view: SetOptions = {
  shading: 'textured',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  texture: { filter: 'bilinear', wrap: 'repeat' },
  camera: { eye: [1.6, 1.4, 3.6], target: [0, 0, 0] },
};

type Sampler = NonNullable<SetOptions['texture']>;

// A blend of texels rounds differently in doubles and in floats by a level of
// 255; a sample within a float's step of a texel's edge may take the other
// texel. Neither is a mistake.
const LEVELS = 2;

/** A quad going away to the right, seen in perspective: 8 x 6 seeded texels across it, uv from `lo` to `hi`. */
function tiltedQuad(lo: number, hi: number): ViewMesh {
  return quad([[-1.7, -1.1, -2.6], [1.5, -1.2, -4.4], [1.5, 1.2, -4.6], [-1.7, 1.1, -2.4]], [[lo, hi], [hi, hi], [hi, lo], [lo, lo]]);
}

/** The student's picture of the tilted quad against the reference's, for one sampler. */
function quadCheck(what: string, lo: number, hi: number, sampler: Sampler, allowed: number) {
  return (runner: LabRunner): Finding => {
    seededTexture(runner, 1101, 8, 6);
    const mesh = tiltedQuad(lo, hi);
    loadViewMesh(runner, mesh, { shading: 'textured', texture: sampler, ...UNLIT });
    const { yours, reference } = drawBoth(runner);
    const compared = `your picture of a quad in perspective, 8 x 6 seeded texels, uv from ${lo} to ${hi}, ${sampler.filter} and ${sampler.wrap}, against the reference's: ${what}`;
    return closePicturesFinding(compared, mesh.width, mesh.height, yours, reference, LEVELS, allowed);
  };
}

/**
 * Under a 4096 x 1 texture whose texels spell their own number, the texel each
 * pixel shows, yours against the reference's, within `texels`.
 */
function texelCheck(what: string, mesh: ViewMesh, wrap: Sampler['wrap'], texels: number) {
  return (runner: LabRunner): Finding => {
    uTexture(runner);
    loadViewMesh(runner, mesh, { shading: 'textured', texture: { filter: 'nearest', wrap }, ...UNLIT });
    const { yours, reference } = drawBoth(runner);
    const mine = texelNumbers(yours), theirs = texelNumbers(reference);
    const m = compareNumbers(mine, theirs, texels);
    const compared = `the texel of 4096 (nearest, ${wrap}) each of ${mesh.width}x${mesh.height} pixels shows, yours against the reference's: ${what}`;
    const finding = numbersFinding(compared, m, texels, (p) => `the texel at ${pixelName(p, mesh.width)}`);
    const off = (p: number) => !(Math.abs(mine[p] - theirs[p]) <= texels);
    return { ...finding, picture: picture(mesh.width, mesh.height, yours, reference, off) };
  };
}

function scenePicture(runner: LabRunner): Finding {
  runner.core.makeTexture('checker', 256);
  const { yours, reference } = drawScene(runner, scene, 1.3, { ...view, ...LIT });
  return closePicturesFinding("the lab's cube, checker texture, bilinear and repeat, lit, drawn by your raster stage against the reference's", yours.width, yours.height, yours.pixels, reference.pixels, LEVELS, 8);
}

// Spot's own unwrap: seams, islands of every size and slant, under the checker (its
// painted texture would need a PNG decoder wherever the checks run, Node included).
const SPOT: SetOptions = { ...view, ...LIT, width: 320, height: 240, camera: { eye: [1.5, 0.9, 1.9], target: [0, 0, 0] } };

function spotPicture(runner: LabRunner): Finding {
  runner.loadModel('spot');
  runner.core.makeTexture('checker', 256);
  runner.set({ ...SPOT, background: [20, 23, 29], debug: 'none' });
  const { yours, reference } = drawBoth(runner);
  return closePicturesFinding("Spot the cow (5,856 triangles, her own texture coordinates) under the checker, bilinear and repeat, lit, drawn by your raster stage against the reference's", 320, 240, yours, reference, LEVELS, 12);
}

export const lab: LabChecks = {
  number: 11,
  models: ['spot'],
  stages: ['raster'],
  checks: [
    { id: 'perspective', title: 'A plane at a grazing angle', run: texelCheck('a plane 89.9 degrees from the view direction, 200 units deep, within 2 texels', grazingPlane() as ViewMesh, 'clamp', 2) },
    { id: 'nearest', title: 'Nearest texel', run: quadCheck('the texel that holds each sample', 0, 1, { filter: 'nearest', wrap: 'repeat' }, 12) },
    { id: 'bilinear', title: 'Bilinear filtering', run: quadCheck('the four texels around each sample, blended', 0, 1, { filter: 'bilinear', wrap: 'repeat' }, 12) },
    { id: 'repeat', title: 'Repeat, below zero too', run: quadCheck('the texture over and over', -1.3, 1.7, { filter: 'nearest', wrap: 'repeat' }, 24) },
    { id: 'clamp', title: 'Clamp to the edge', run: quadCheck('the edge texels outside [0, 1]', -0.6, 1.4, { filter: 'bilinear', wrap: 'clamp' }, 12) },
    { id: 'precision', title: 'Coordinates near 10 000', run: texelCheck('u from 10000.125 to 10000.875, within 1 texel', shiftedQuad(1e4) as ViewMesh, 'repeat', 1) },
    { id: 'spot', title: 'Spot', run: spotPicture },
    { id: 'picture', title: 'The picture', run: scenePicture },
  ],
};
