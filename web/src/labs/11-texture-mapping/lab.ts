// Lab 11, Texture mapping: the raster stage looks up a texture at every pixel.
// Texture coordinates interpolated perspective-correctly, the texture sampled
// nearest or bilinear, coordinates outside [0, 1] wrapped by repeat or clamp.
import { closePicturesFinding, compareNumbers, numbersFinding, pictureOf, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { COVERAGE } from '../given';
import type { LabRunner } from '../lab-runner';
import { LAB_BACKGROUND, type LabScene } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { grazingPlane, shiftedQuad } from '../hard-case-scenes.js';
import { drawScene } from '../scene-checks';
import {
  LIT,
  UNLIT,
  drawBoth,
  loadViewMesh,
  pixelName,
  quad,
  seededTexture,
  texelNumbers,
  uTexture,
  type ViewMesh,
} from '../texture-checks';

const scene: LabScene = {
  shape: 'cube',
  objects: [{ scale: [0.9, 0.9, 0.9], spin: [12, 20, 0] }],
};

const view: Options = {
  shading: 'textured',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  texture: { filter: 'bilinear', wrap: 'repeat' },
  camera: { eye: [1.6, 1.4, 3.6], target: [0, 0, 0] },
};

type Sampler = NonNullable<Options['texture']>;

// A blend of texels rounds differently in doubles and in floats by a level of
// 255; a sample within a float's step of a texel's edge may take the other
// texel. Neither is a mistake.
const LEVELS = 2;

/** A quad going away to the right, seen in perspective: 8 x 6 seeded texels across it, uv from `lo` to `hi`. */
function tiltedQuad(lo: number, hi: number): ViewMesh {
  return quad(
    [
      [-1.7, -1.1, -2.6],
      [1.5, -1.2, -4.4],
      [1.5, 1.2, -4.6],
      [-1.7, 1.1, -2.4],
    ],
    [
      [lo, hi],
      [hi, hi],
      [hi, lo],
      [lo, lo],
    ],
  );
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
    const mine = texelNumbers(yours),
      theirs = texelNumbers(reference);
    const m = compareNumbers(mine, theirs, texels);
    const compared = `the texel of 4096 (nearest, ${wrap}) each of ${mesh.width}x${mesh.height} pixels shows, yours against the reference's: ${what}`;
    const finding = numbersFinding(compared, m, texels, (p) => `the texel at ${pixelName(p, mesh.width)}`);
    const off = (p: number) => !(Math.abs(mine[p] - theirs[p]) <= texels);
    return { ...finding, picture: pictureOf(mesh.width, mesh.height, yours, reference, off) };
  };
}

/**
 * A floor running from 1 to 40 units ahead under one plain colour, lit by a point
 * light just above its near edge: the light the view stage worked out at the
 * corners falls from bright near the eye to dim far off. Blended with the
 * screen's weights, the far corners' dimness would reach halfway down the rows
 * the near half covers; with the perspective-correct weights, as the instructions
 * ask, it stays in the few rows the far half covers.
 */
function recedingLight(runner: LabRunner): Finding {
  runner.core.setTexture(
    Uint8Array.from({ length: 16 }, (_, k) => (k % 4 === 3 ? 255 : 230)),
    2,
    2,
  );
  const mesh = quad(
    [
      [-3, -1, -1],
      [3, -1, -1],
      [3, -1, -40],
      [-3, -1, -40],
    ],
    [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ],
    120,
    90,
  );
  loadViewMesh(runner, mesh, {
    shading: 'textured',
    texture: { filter: 'nearest', wrap: 'clamp' },
    material: { ambient: 0.05, diffuse: 0.95, specular: 0 },
    lights: [{ kind: 'point', position: [0, -0.4, -1.5], color: [1, 1, 1] }],
  });
  const { yours, reference } = drawBoth(runner);
  const compared =
    "your picture of a floor running from 1 to 40 units ahead, one plain colour, lit by a point light just above its near edge (bright corners near, dim ones far), against the reference's";
  return closePicturesFinding(compared, mesh.width, mesh.height, yours, reference, LEVELS, 12);
}

function scenePicture(runner: LabRunner): Finding {
  runner.core.makeTexture('checker', 256);
  const { yours, reference } = drawScene(runner, scene, 1.3, { ...view, ...LIT });
  return closePicturesFinding(
    "the lab's cube, checker texture, bilinear and repeat, lit, drawn by your raster stage against the reference's",
    yours.width,
    yours.height,
    yours.pixels,
    reference.pixels,
    LEVELS,
    8,
  );
}

// Spot's own unwrap: seams, islands of every size and slant, under the checker (its
// painted texture would need a PNG decoder wherever the checks run, Node included).
const SPOT: Options = { ...view, ...LIT, width: 320, height: 240, camera: { eye: [1.5, 0.9, 1.9], target: [0, 0, 0] } };

function spotPicture(runner: LabRunner): Finding {
  runner.loadModel('spot');
  runner.core.makeTexture('checker', 256);
  runner.set({ ...SPOT, background: LAB_BACKGROUND, debug: 'none' });
  const { yours, reference } = drawBoth(runner);
  return closePicturesFinding(
    "Spot the cow (5,856 triangles, her own texture coordinates) under the checker, bilinear and repeat, lit, drawn by your raster stage against the reference's",
    320,
    240,
    yours,
    reference,
    LEVELS,
    12,
  );
}

export default defineLab({
  number: 11,
  title: 'Texture mapping',
  summary:
    'The raster stage samples a texture: coordinates blended perspective-correctly, nearest and bilinear filtering, repeat and clamp.',
  scene,
  view,
  models: ['spot'],
  stages: ['raster'],
  given: COVERAGE,
  checks: [
    {
      id: 'perspective',
      title: 'A plane at a grazing angle',
      run: texelCheck(
        'a plane 89.9 degrees from the view direction, 200 units deep, within 2 texels',
        grazingPlane() as ViewMesh,
        'clamp',
        2,
      ),
    },
    {
      id: 'nearest',
      title: 'Nearest texel',
      run: quadCheck('the texel that holds each sample', 0, 1, { filter: 'nearest', wrap: 'repeat' }, 12),
    },
    {
      id: 'bilinear',
      title: 'Bilinear filtering',
      run: quadCheck('the four texels around each sample, blended', 0, 1, { filter: 'bilinear', wrap: 'repeat' }, 12),
    },
    {
      id: 'repeat',
      title: 'Repeat, below zero too',
      run: quadCheck('the texture over and over', -1.3, 1.7, { filter: 'nearest', wrap: 'repeat' }, 24),
    },
    {
      id: 'clamp',
      title: 'Clamp to the edge',
      run: quadCheck('the edge texels outside [0, 1]', -0.6, 1.4, { filter: 'bilinear', wrap: 'clamp' }, 12),
    },
    {
      id: 'precision',
      title: 'Coordinates near 10 000',
      run: texelCheck('u from 10000.125 to 10000.875, within 1 texel', shiftedQuad(1e4) as ViewMesh, 'repeat', 1),
    },
    { id: 'light', title: 'Light blended on the surface', run: recedingLight },
    { id: 'spot', title: 'Spot', run: spotPicture },
    { id: 'picture', title: 'The picture', run: scenePicture },
  ],
});
