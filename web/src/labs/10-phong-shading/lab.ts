// Lab 10, Phong shading: the raster stage lights every pixel, with the normal
// blended from the corners perspective-correctly and made unit again. The
// checks compare pictures within one 8-bit level (shading-checks.ts: why), on
// coarse spheres where a blended normal is far from unit length, on shiny ones
// seen with the lights in front and behind, and on a plane running away from
// the eye, where a blend on the screen is not a blend on the surface.
import { closePicturesFinding, between, show, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { COVERAGE } from '../given';
import { seeded } from '../seeded.js';
import type { Material, Options } from '../../engine/options';
import type { LabRunner } from '../lab-runner';
import { LAB_BACKGROUND, IDENTITY, pose, setPose, type LabScene, type Pose } from '../../engine/lab-scene';
import { drawScene } from '../scene-checks';
import { firstFailing, withMaterial } from '../shading-checks';

const scene: LabScene = {
  shape: 'torus',
  objects: [
    { scale: [0.8, 0.8, 0.8], translate: [-0.95, 0, 0], spin: [30, 20, 0] },
    { scale: [0.8, 0.8, 0.8], translate: [0.95, 0, 0], spin: [-20, 35, 0] },
  ],
};

const view: Options = {
  shading: 'phong',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 1.1, 3.6], target: [0, 0, 0] },
};

const PHONG: Options = {
  shading: 'phong',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  debug: 'none',
  width: 240,
  height: 150,
  background: LAB_BACKGROUND,
};
// Float and double roundings put a few colours on the other side of a level; a
// few pixels along the edges may snap differently.
const LEVELS = 1;
const ALLOWED = 12;
const FRONT = { eye: [0.6, 1.2, 5.5], target: [0, 0, 0] };
const BEHIND = { eye: [-1.4, 0.8, -5.4], target: [0, 0, 0] };
const SHINY: Material = { ambient: 0.05, diffuse: 0.45, specular: 0.9, shininess: 40 };

/** Seeded poses, side by side: turned every way. */
function poses(seed: number, count: number): Pose[] {
  const random = seeded(seed);
  return Array.from({ length: count }, (_, i) => {
    const r = () => between(random, -180, 180);
    return pose({ rotate: [r(), r(), r()], translate: [2.3 * (i - (count - 1) / 2), between(random, -0.3, 0.3), 0] });
  });
}

/** Coarse spheres (few faces: a blended normal is well short of unit length mid-face), one per pose. */
function coarseSpheres(runner: LabRunner, ps: Pose[]): void {
  runner.core.loadShape('sphere', 10);
  for (let i = 1; i < ps.length; i++) runner.core.addObject();
  ps.forEach((p, i) => {
    setPose(runner.core, i, p);
  });
}

/** The brightest pixels' centre: where the highlight is. */
function highlightAt(rgba: Uint8ClampedArray, width: number): { x: number; y: number; n: number } {
  const lum = (i: number) => rgba[i] + rgba[i + 1] + rgba[i + 2];
  let top = 0;
  for (let i = 0; i < rgba.length; i += 4) top = Math.max(top, lum(i));
  let x = 0,
    y = 0,
    n = 0;
  for (let i = 0; i < rgba.length; i += 4) {
    if (lum(i) < top - 24) continue;
    x += (i / 4) % width;
    y += Math.floor(i / 4 / width);
    n++;
  }
  return { x: x / n, y: y / n, n };
}

/** The spheres drawn by the student's stage and the reference's under `material`, from each camera; the first that differs stands for all. */
function spheres(
  what: string,
  seed: number,
  material: Material,
  cameras: { name: string; camera: Options['camera'] }[],
  withHighlights: boolean,
) {
  return (runner: LabRunner): Finding => {
    runner.set(PHONG);
    return withMaterial(runner, material, () => {
      coarseSpheres(runner, poses(seed, 3));
      const findings = cameras.map(({ name, camera }) => {
        runner.set({ camera });
        const yours = runner.run(true, 'raster'),
          reference = runner.run(false, 'raster');
        const found = closePicturesFinding(
          '',
          yours.width,
          yours.height,
          yours.pixels,
          reference.pixels,
          LEVELS,
          ALLOWED,
        );
        const where = withHighlights ? `; ${highlights(yours.pixels, reference.pixels, yours.width)}` : '';
        return { name: `seen ${name}`, finding: { ...found, detail: `${found.detail}${where}` } };
      });
      return firstFailing(
        `your picture of 3 coarse spheres (10 faces round, 5 from pole to pole), ${what}, lit per pixel by a directional and a point light, against the reference's`,
        findings,
      );
    });
  };
}

function highlights(yours: Uint8ClampedArray, reference: Uint8ClampedArray, width: number): string {
  const a = highlightAt(yours, width),
    b = highlightAt(reference, width);
  const d = Math.hypot(a.x - b.x, a.y - b.y);
  return `the brightest pixels are centred at (${show(a.x)}, ${show(a.y)}) in yours and (${show(b.x)}, ${show(b.y)}) in the reference's, ${show(d)} pixels apart`;
}

/**
 * A floor running from 1 to 40 units in front of the eye, its corners' normals
 * leaning left near the eye and right far away, under a point light. Blended on
 * the screen, the far half's normals would crowd into the few rows it covers.
 */
function receding(runner: LabRunner): Finding {
  const positions = new Float32Array([-3, -1, -1, 3, -1, -1, 3, -1, -40, -3, -1, -40]);
  const lean = (x: number) => [x / Math.hypot(x, 1), 1 / Math.hypot(x, 1), 0];
  const normals = new Float32Array([...lean(-1.2), ...lean(-1.2), ...lean(1.2), ...lean(1.2)]);
  runner.core.loadMesh({ positions, indices: new Uint32Array([0, 1, 2, 0, 2, 3]), normals });
  setPose(runner.core, 0, IDENTITY); // loading centred the mesh: put it back where it was given
  runner.set({
    ...PHONG,
    cull: false,
    camera: { eye: [0, 0, 0], target: [0, -0.25, -1], fovY: 60, near: 0.5, far: 60 },
  });
  return withMaterial(runner, { specular: 0 }, () => {
    const yours = runner.run(true, 'raster'),
      reference = runner.run(false, 'raster');
    const compared =
      "your picture of a floor running from 1 to 40 units ahead, its normals leaning one way near the eye and the other far away, against the reference's";
    return closePicturesFinding(compared, yours.width, yours.height, yours.pixels, reference.pixels, LEVELS, ALLOWED);
  });
}

/** The lab's tori as the lab shows them, and shiny from behind them, where the lights are behind most of what the eye sees; the first that differs stands for both. */
function picture(runner: LabRunner): Finding {
  const drawn = (name: string, camera?: Options['camera']) => {
    const { yours, reference } = drawScene(runner, scene, 1.7, { ...PHONG, ...view, ...(camera && { camera }) });
    const f = closePicturesFinding('', yours.width, yours.height, yours.pixels, reference.pixels, LEVELS, ALLOWED);
    return {
      name,
      finding: { ...f, detail: `${f.detail}; ${highlights(yours.pixels, reference.pixels, yours.width)}` },
    };
  };
  const findings = [
    drawn('as the lab shows them'),
    withMaterial(runner, SHINY, () => drawn('shiny, from behind', { eye: [-0.4, 1.0, -3.6], target: [0, 0, 0] })),
  ];
  return firstFailing(
    "the lab's tori, lit per pixel by your raster stage, as the lab shows them and shiny from behind, against the reference's",
    findings,
  );
}

const FROM_BOTH: { name: string; camera: Options['camera'] }[] = [
  { name: 'from behind', camera: BEHIND },
  { name: 'from the front', camera: FRONT },
];

export default defineLab({
  number: 10,
  title: 'Phong shading',
  summary:
    'The raster stage lights every pixel: normals blended perspective-correctly, made unit again, and the Phong model.',
  scene,
  view,
  stages: ['raster'],
  given: COVERAGE,
  checks: [
    {
      id: 'diffuse',
      title: 'Diffuse light per pixel',
      run: spheres(
        'without highlights (ks = 0)',
        1001,
        { specular: 0 },
        [{ name: 'from the front', camera: FRONT }],
        false,
      ),
    },
    {
      id: 'highlights',
      title: 'Highlights where they belong',
      run: spheres(
        `shiny (ka ${SHINY.ambient}, kd ${SHINY.diffuse}, ks ${SHINY.specular}, n ${SHINY.shininess}), seen from the front and from behind`,
        1002,
        SHINY,
        FROM_BOTH,
        true,
      ),
    },
    { id: 'perspective', title: 'Normals blended on the surface', run: receding },
    { id: 'picture', title: 'The picture', run: picture },
  ],
});
