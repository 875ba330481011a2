// Lab 7, Z-buffer (the paper's A7): the depth test in the raster stage. Cubes
// that pass through each other, which no drawing order can show right: the
// z-buffer keeps, at every pixel, the nearest surface drawn there so far.
import { between, compareNumbers, numbersFinding, pictureFinding, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import { pictureCheck } from '../scene-checks';
import type { LabRunner } from '../lab-runner';
import type { LabScene } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { H, W, coplanarQuad, loadTriangles, type Tri, TRIANGLE_COLOURS } from '../raster-checks';

const scene: LabScene = {
  shape: 'cube',
  objects: [
    { scale: [1.1, 0.5, 0.5], spin: [0, 25, 0] },
    { scale: [0.5, 1.1, 0.5], spin: [0, -25, 0] },
    { scale: [0.5, 0.5, 1.1], spin: [30, 0, 0] },
  ],
};

const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [2.2, 2.0, 4.2], target: [0, 0, 0] },
};

const DEPTH: Options = { raster: 'halfspace', zbuffer: true };
// Window depth is 0 to 1; a float holds it to about 6e-8.
const DEPTH_TOLERANCE = 1e-6;
// Each triangle has a colour of its own (TRIANGLE_COLOURS), so the picture shows
// which one won each pixel. With the z-buffer on the view stage does not sort:
// triangles come in the list's order.

/** Seeded overlapping triangles at different depths and slopes, each its own colour; every other one wound the other way. */
function stack(seed: number): Tri[] {
  const random = seeded(seed);
  return Array.from({ length: 6 }, (_, t) => {
    const cx = between(random, 30, 66),
      cy = between(random, 20, 44),
      z = between(random, -3, 3);
    const corners = [0, 1, 2].map((k) => {
      const a = (2 * Math.PI * k) / 3 + between(random, -0.4, 0.4),
        r = between(random, 18, 30);
      return [cx + r * Math.cos(a), cy + r * Math.sin(a), z + between(random, -2.5, 2.5)];
    });
    return (t % 2 ? corners.reverse() : corners).flat();
  });
}

/** Loads triangles, each with its colour, to be drawn in this order (with the z-buffer unless `options` say otherwise). */
function load(
  runner: LabRunner,
  tris: Tri[],
  colours = tris.map((_, i) => TRIANGLE_COLOURS[i % TRIANGLE_COLOURS.length]),
  options = DEPTH,
): void {
  loadTriangles(runner, tris, options, colours);
}

/** Triangles drawn with the student's stage and the reference's: both frames after the raster stage. */
function draw(runner: LabRunner, tris: Tri[], options = DEPTH) {
  load(runner, tris, undefined, options);
  return { yours: runner.run(true, 'raster'), reference: runner.run(false, 'raster') };
}

function picturesOf(what: string, tris: () => Tri[], options = DEPTH) {
  return (runner: LabRunner): Finding => {
    const { yours, reference } = draw(runner, tris(), options);
    return pictureFinding(what, W, H, yours.pixels, reference.pixels, 0);
  };
}

// No z-buffer (frame.depth is null): the view stage sorts far to near, culling
// drops the triangles wound away from the eye, and every covered pixel is drawn.
const NO_DEPTH: Options = { raster: 'halfspace', zbuffer: false, cull: true };

function depthValues(runner: LabRunner): Finding {
  const { yours, reference } = draw(runner, stack(701));
  if (!yours.depth || !reference.depth) throw new Error('the frame has no z-buffer');
  const m = compareNumbers(yours.depth, reference.depth, DEPTH_TOLERANCE);
  const compared = `the depth buffer after your raster stage against the reference's, ${W}x${H} pixels under 6 seeded triangles (1 where nothing was drawn)`;
  return numbersFinding(compared, m, DEPTH_TOLERANCE, (p) => `pixel (${p % W}, ${Math.floor(p / W)})`, [
    yours.depth.length,
    reference.depth.length,
  ]);
}

/** The same triangles drawn first to last and last to first, by the student's stage: the z-buffer makes the order not matter. */
function anyOrder(runner: LabRunner): Finding {
  const tris = stack(702);
  const colours = tris.map((_, i) => TRIANGLE_COLOURS[i % TRIANGLE_COLOURS.length]);
  load(runner, tris, colours);
  const forward = runner.run(true, 'raster').pixels;
  load(runner, [...tris].reverse(), [...colours].reverse());
  const backward = runner.run(true, 'raster').pixels;
  const compared =
    'your picture of 6 seeded triangles drawn last to first against your picture of them drawn first to last';
  const f = pictureFinding(compared, W, H, backward, forward, 0);
  const detail = f.pass
    ? 'the same picture either way: the nearest surface wins wherever it comes in the order'
    : `${f.numbers.differing} of ${W * H} pixels change with the order: there the surface drawn later wins, not the nearest`;
  return { ...f, detail };
}

/** Two triangles through each other: each is in front on one side of the line where they cross. */
function crossing(): Tri[] {
  return [
    [14.5, 10.25, 2, 80.75, 20.5, -2, 30.25, 56.5, 2],
    [16.25, 50.5, -2.5, 82.5, 44.75, 2.5, 40.5, 6.25, -1.5],
  ];
}

export default defineLab({
  number: 7,
  title: 'Z-buffer',
  paper: 'A7',
  summary: 'The depth test: window depth at every pixel, the nearest kept, ties to the first drawn.',
  scene,
  view,
  stages: ['raster'],
  checks: [
    { id: 'depth-values', title: 'Depth at every pixel', run: depthValues },
    {
      id: 'nearest-wins',
      title: 'The nearest surface wins',
      run: picturesOf(
        "your picture of 6 seeded overlapping triangles at different depths against the reference's",
        () => stack(703),
      ),
    },
    { id: 'any-order', title: 'The same picture in any order', run: anyOrder },
    {
      id: 'interpenetrating',
      title: 'Triangles through each other',
      run: picturesOf("your picture of two triangles that pass through each other against the reference's", crossing),
    },
    {
      id: 'coplanar',
      title: 'Ties go to the first drawn',
      run: picturesOf(
        "your picture of a quad and a triangle on the same plane, drawn after it, against the reference's",
        coplanarQuad,
      ),
    },
    {
      id: 'z-buffer-off',
      title: 'Without a z-buffer, every pixel drawn',
      run: picturesOf(
        "your picture of 6 seeded triangles with the z-buffer off (frame.depth null) and culling on, painted far to near, against the reference's",
        () => stack(704),
        NO_DEPTH,
      ),
    },
    pictureCheck({
      id: 'picture',
      title: 'The picture',
      scene,
      t: 1.6,
      options: view,
      allowed: 12,
      compared: "the lab's cubes, through each other, drawn by your raster stage against the reference's",
    }),
  ],
});
