// Lab 12, Bump mapping: per-pixel Phong with the normal tilted by the slope of a
// height map. The surface is not moved; only the light sees the bumps.
import { closePicturesFinding, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { COVERAGE } from '../given';
import type { Edit, LabRunner } from '../lab-runner';
import { LAB_BACKGROUND, type LabScene } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { drawScene } from '../scene-checks';
import { LIT, isBackground, drawBoth, loadViewMesh, quad, type Point, type ViewMesh } from '../texture-checks';

const scene: LabScene = {
  shape: 'sphere',
  objects: [{ scale: [1.05, 1.05, 1.05], spin: [0, 18, 0] }],
};

const view: Options = {
  shading: 'bump',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  texture: { filter: 'bilinear', wrap: 'repeat' },
  camera: { eye: [0, 0.5, 3.6], target: [0, 0, 0] },
};

// As in Lab 11: doubles against floats move a colour by a level here and
// there, and a pixel near a highlight or a mortar line by a little more.
const LEVELS = 3;
const BUMP: Options = { shading: 'bump', texture: { filter: 'bilinear', wrap: 'repeat' }, ...LIT };

/** A wall going away to the right, `bricks` times the texture across it. */
function wall(bricks: number): ViewMesh {
  return quad(
    [
      [-1.7, -1.1, -2.6],
      [1.5, -1.2, -4.0],
      [1.5, 1.2, -4.2],
      [-1.7, 1.1, -2.4],
    ],
    [
      [0, bricks],
      [bricks, bricks],
      [bricks, 0],
      [0, 0],
    ],
    160,
    110,
  );
}

/** Two walls side by side, the right one's uv laid out upside down (v up the wall, as a mirrored texture has it). */
function mirroredWalls(): ViewMesh {
  const left: Point[] = [
    [-2.2, -1, -3],
    [-0.2, -1, -3.4],
    [-0.2, 1, -3.4],
    [-2.2, 1, -3],
  ];
  const right: Point[] = [
    [0.2, -1, -3.4],
    [2.2, -1, -3],
    [2.2, 1, -3],
    [0.2, 1, -3.4],
  ];
  return {
    points: [...left, ...right],
    indices: [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7],
    uvs: [
      [0, 1],
      [1, 1],
      [1, 0],
      [0, 0],
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ],
    width: 180,
    height: 90,
  };
}

/**
 * Every tangent moved by `lean` times its normal after the view stage, towards it
 * or (lean < 0) away: what interpolation does to tangents, much magnified. It
 * leans by atan(lean).
 */
function tilted(lean: number): Edit {
  return {
    after: 'view',
    edit(frame) {
      const t = frame.tangents,
        n = frame.normals;
      for (let k = 0; k < t.length; k++) t[k] += lean * n[k];
    },
  };
}

/** A coarse sphere in bricks, seen close: every vertex its own normal and tangent, each tangent leaning 31 degrees away from its normal. */
function bentSphere(runner: LabRunner): Finding {
  bricks(runner);
  runner.core.loadShape('sphere', 8);
  runner.set({
    ...BUMP,
    width: 140,
    height: 110,
    cull: true,
    zbuffer: true,
    debug: 'none',
    raster: 'halfspace',
    background: LAB_BACKGROUND,
    camera: { eye: [0.5, 0.6, 2.6], target: [0, 0, 0], up: [0, 1, 0], fovY: 50 },
  });
  const { yours, reference } = drawBoth(runner, tilted(-0.6));
  return closePicturesFinding(
    "your picture of a coarse sphere in bricks whose tangents lean 31 degrees away from the normal against the reference's",
    140,
    110,
    yours,
    reference,
    LEVELS,
    12,
  );
}

function pictures(
  what: string,
  mesh: () => ViewMesh,
  texture: (runner: LabRunner) => void,
  options: Options = {},
  edit?: Edit,
) {
  return (runner: LabRunner): Finding => {
    texture(runner);
    const m = mesh();
    loadViewMesh(runner, m, { ...BUMP, ...options });
    const { yours, reference } = drawBoth(runner, edit);
    return closePicturesFinding(
      `your picture of ${what} against the reference's`,
      m.width,
      m.height,
      yours,
      reference,
      LEVELS,
      12,
    );
  };
}

const bricks = (runner: LabRunner) => runner.core.makeTexture('bricks', 64);

/** A grey ramp that rises along u, 16 levels a texel, 8 texels to a turn. */
function ramp(runner: LabRunner): void {
  const rgba = new Uint8Array(4 * 8);
  for (let i = 0; i < 8; i++) rgba.set([40 + 16 * i, 40 + 16 * i, 40 + 16 * i, 255], 4 * i);
  runner.core.setTexture(rgba, 8, 1);
}

/** A wall facing the camera, lit from the left: where the height rises to the right, the normal leans left, into the light. */
function rises(runner: LabRunner): Finding {
  ramp(runner);
  const m = quad(
    [
      [-1.6, -1, -3],
      [1.6, -1, -3],
      [1.6, 1, -3],
      [-1.6, 1, -3],
    ],
    [
      [0, 1],
      [0.9, 1],
      [0.9, 0],
      [0, 0],
    ],
    128,
    80,
  );
  loadViewMesh(runner, m, {
    ...BUMP,
    texture: { filter: 'bilinear', wrap: 'clamp' },
    material: { ambient: 0.1, diffuse: 0.9, specular: 0 },
    lights: [{ kind: 'directional', direction: [-1, 0, 1] }],
  });
  const { yours, reference } = drawBoth(runner);
  const f = closePicturesFinding(
    "your picture of a wall whose height rises to the right, lit from the left, against the reference's",
    m.width,
    m.height,
    yours,
    reference,
    LEVELS,
    12,
  );
  const [y, r] = [meanGreen(yours), meanGreen(reference)].map((x) => Math.round(x * 10) / 10);
  return {
    ...f,
    detail: `${f.detail}; mean green level yours ${y}, the reference's ${r} (a normal leaning into the light is brighter)`,
    numbers: { ...f.numbers, yoursMean: y, referenceMean: r },
  };
}

/** The mean green level over the pixels the wall covers. */
function meanGreen(rgba: Uint8ClampedArray): number {
  let sum = 0,
    n = 0;
  for (let p = 0; p < rgba.length / 4; p++) if (!isBackground(rgba, p)) (sum += rgba[4 * p + 1]), n++;
  return n ? sum / n : 0;
}

/** A sphere under a height map of one level: bump mapping then is plain Phong, the reference's. */
function flat(runner: LabRunner): Finding {
  const grey = [150, 120, 90];
  runner.core.setTexture(
    Uint8Array.from({ length: 4 * 16 }, (_, k) => (k % 4 === 3 ? 255 : grey[k % 4])),
    4,
    4,
  );
  runner.core.loadShape('sphere');
  runner.set({
    ...BUMP,
    width: 120,
    height: 120,
    cull: true,
    zbuffer: true,
    debug: 'none',
    raster: 'halfspace',
    background: LAB_BACKGROUND,
    camera: { eye: [0, 0.4, 3.2], target: [0, 0, 0], up: [0, 1, 0], fovY: 45 },
  });
  const yours = runner.run(true, 'raster').pixels;
  runner.set({ shading: 'phong', material: { ...LIT.material, albedo: grey.map((c) => c / 255) } });
  const reference = runner.run(false, 'raster').pixels;
  return closePicturesFinding(
    "your bump-mapped sphere under a flat height map against the reference's plain Phong picture of it",
    120,
    120,
    yours,
    reference,
    LEVELS,
    12,
  );
}

function scenePicture(runner: LabRunner): Finding {
  bricks(runner);
  const { yours, reference } = drawScene(runner, scene, 1.1, { ...view, ...LIT });
  return closePicturesFinding(
    "the lab's sphere, bricks, drawn by your raster stage against the reference's",
    yours.width,
    yours.height,
    yours.pixels,
    reference.pixels,
    LEVELS,
    24,
  );
}

export default defineLab({
  number: 12,
  title: 'Bump mapping',
  summary:
    'The raster stage tilts every pixel\u2019s normal by the slope of a height map, then lights it: relief on a flat surface.',
  scene,
  view,
  stages: ['raster'],
  given: COVERAGE,
  checks: [
    {
      id: 'bricks',
      title: 'A brick wall',
      run: pictures('a brick wall in perspective, 3 x 3 times the bricks texture', () => wall(3), bricks),
    },
    { id: 'rises', title: 'The normal leans away from a rise', run: rises },
    { id: 'flat', title: 'A flat height map is plain Phong', run: flat },
    {
      id: 'mirrored',
      title: 'A mirrored uv layout',
      run: pictures('two brick walls, the right one with v running up it', mirroredWalls, bricks),
    },
    {
      id: 'tangent',
      title: 'Tangents bent off the surface',
      run: pictures(
        'a brick wall whose tangents lean 39 degrees towards the normal',
        () => wall(2),
        bricks,
        {},
        tilted(0.8),
      ),
    },
    { id: 'tangent-curved', title: 'Tangents bent on a curved surface', run: bentSphere },
    { id: 'picture', title: 'The picture', run: scenePicture },
  ],
});
