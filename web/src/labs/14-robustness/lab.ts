// Lab 14, Robustness: the raster stage made exact. The checks are the hard
// cases of the pipeline's own test suite (web/src/labs/hard-case-scenes.js), each
// scene drawn whole by the student's stage and by the reference's exact
// half-space rasterizer: the pictures must agree to the pixel. Where a fill
// rule is at stake, each triangle is also drawn alone and the check counts how
// many triangles covered each pixel: exactly one inside a mesh.
import { pictureFinding, type Check, type Finding, type LabChecks } from '../../engine/lab-check';
import { loadHardCase, worstCase } from '../hard-case-checks';
import { pictureCheck } from '../scene-checks';
import type { LabRunner } from '../../engine/lab-runner';
import { H, W, countPicture, loadTriangles, only, type Tri } from '../raster-checks';
import {
  COPLANAR, DEGENERATE, FAN, FAR_OFF_SCREEN, GRIDS, NEAR_PLANE, nearPlaneTogether, perspectiveSubpixel, planesApart,
  randomSubpixel, SLIVER_PAIRS, viewScene, type Scene,
} from '../hard-case-scenes.js';

// The live scene is lab 13's two teapots: the raster stage made fast there is made exact here.
import { scene, view } from '../13-performance/lab';
export { scene, view };

interface Case {
  name: string;
  scene: Scene;
}

const named = (cases: Record<string, Scene>, prefix = ''): Case[] => Object.entries(cases).map(([name, scene]) => ({ name: prefix + name, scene }));

/** Each scene drawn whole, by the student's stage and the reference's: the same pictures, to the pixel. */
function samePictures(id: string, title: string, what: string, cases: () => Case[]): Check {
  return {
    id,
    title,
    run(runner): Finding {
      const results = cases().map(({ name, scene: s }) => {
        loadHardCase(runner, s, {});
        const yours = runner.run(true, 'raster'), reference = runner.run(false, 'raster');
        return { name, finding: pictureFinding(name, s.width, s.height, yours.pixels, reference.pixels, 0) };
      });
      return worstCase(`your picture of each of ${results.length} ${what} against the exact reference's, to the pixel (the pictures: the scene that differs most)`, results);
    },
  };
}

/** How many of the scene's triangles cover each pixel, each drawn alone (up to 255). */
function coverCounts(runner: LabRunner, student: boolean, s: Scene): Uint8Array {
  const counts = new Uint8Array(s.width * s.height);
  for (let t = 0; t < s.indices.length / 3; t++) {
    const { pixels } = runner.run(student, 'raster', only(t));
    for (let p = 0; p < counts.length; p++) if ((pixels[4 * p] | pixels[4 * p + 1] | pixels[4 * p + 2]) && counts[p] < 255) counts[p]++;
  }
  return counts;
}

/** Meshes whose triangles share edges: every pixel covered as often as the reference covers it, inside exactly once. */
function sharedEdges(runner: LabRunner): Finding {
  const cases: Case[] = [
    { name: 'the fan of 1,000 thin triangles', scene: FAN.scene },
    ...named(GRIDS, 'the '),
    ...SLIVER_PAIRS.map(({ scene: s }, k) => ({ name: `sliver pair ${k + 1} on a line of centres`, scene: s })),
  ];
  const results = cases.map(({ name, scene: s }) => {
    loadHardCase(runner, s, {});
    const yours = coverCounts(runner, true, s), reference = coverCounts(runner, false, s);
    let twice = 0, gaps = 0, differing = 0;
    for (let p = 0; p < yours.length; p++) {
      if (yours[p] > 1) twice++;
      if (yours[p] === 0 && reference[p] > 0) gaps++;
      if (yours[p] !== reference[p]) differing++;
    }
    const picture = pictureFinding(name, s.width, s.height, countPicture(yours), countPicture(reference), 0);
    const detail = differing === 0
      ? 'every pixel covered as often as the reference covers it'
      : `${twice} pixels covered twice or more (double hits on shared edges), ${gaps} covered by none where the reference covers them (cracks); ${differing} differ from the reference's counts`;
    return { name, finding: { ...picture, pass: differing === 0, detail, numbers: { twice, gaps, differing, pixels: yours.length } } };
  });
  return worstCase(
    `how many triangles cover each pixel, every triangle of ${results.length} meshes drawn alone by your stage, against the reference's counts (grey once, red more than once)`,
    results,
  );
}

/** Triangles reaching past each side of a 96x64 framebuffer, in front of one over all of it. */
function acrossTheEdges(runner: LabRunner): Finding {
  const flat = (z: number, ...xy: number[]): Tri => [0, 1, 2].flatMap((k) => [xy[2 * k], xy[2 * k + 1], z]);
  const tris: Tri[] = [
    flat(-2, -300.5, -200.25, 400.75, -150.5, 20.25, 500.5),
    flat(1, -40.25, 6.5, 30.75, 18.25, 2.5, 44.5), flat(1, 70.5, 8.25, 150.75, 24.5, 88.25, 58.5),
    flat(1, 28.5, -60.5, 60.25, 14.5, 18.75, 10.25), flat(1, 44.5, 40.25, 66.75, 130.5, 30.25, 60.5),
  ];
  const colours = [[0.3, 0.3, 0.35], [0.9, 0.4, 0.3], [0.35, 0.8, 0.4], [0.35, 0.55, 0.95], [0.95, 0.8, 0.3]];
  loadTriangles(runner, tris, { raster: 'halfspace', zbuffer: true }, colours);
  const yours = runner.run(true, 'raster'), reference = runner.run(false, 'raster');
  return pictureFinding(`your picture of 4 triangles reaching past the sides of a ${W}x${H} framebuffer, in front of one over all of it, against the reference's`, W, H, yours.pixels, reference.pixels, 0);
}


export const lab: LabChecks = {
  number: 14,
  stages: ['raster'],
  checks: [
    samePictures('subpixel', 'Subpixel triangles and slivers', 'scenes of subpixel triangles and slivers of aspect 10⁶', () => [
      { name: '1,500 subpixel triangles and 100 slivers', scene: randomSubpixel(99) },
      { name: '3,000 small triangles and slivers in perspective', scene: perspectiveSubpixel(2024) },
    ]),
    { id: 'shared-edges', title: 'Shared edges covered once', run: sharedEdges },
    { id: 'framebuffer-edges', title: 'Cut at the framebuffer', run: acrossTheEdges },
    samePictures('far-off-screen', 'Vertices far off the screen', 'scenes with vertices up to 10⁷ pixels away (clipped to the guard band, 2¹⁴ pixels)', () => named(FAR_OFF_SCREEN)),
    samePictures('degenerate', 'Degenerate triangles', 'scenes of triangles with no area (repeated and collinear corners, edge-on planes): no pixels', () => [
      { name: 'on the screen', scene: DEGENERATE.screen },
      { name: 'in view space', scene: DEGENERATE.view },
    ]),
    samePictures('near-plane', 'Through the near plane', 'triangles that cross the near plane or lie behind the eye, clipped by the screen stage', () => [
      ...named(Object.fromEntries(Object.entries(NEAR_PLANE).map(([name, points]) => [name, viewScene({ points, indices: [0, 1, 2] })]))),
      { name: 'all of them together', scene: nearPlaneTogether() },
    ]),
    samePictures('depth-order', 'Coplanar and nearly coplanar', 'pairs on one plane or 10⁻³ apart at distance 1,000', () => [
      ...Object.entries(COPLANAR).map(([name, c]) => ({ name: `coplanar, ${name}`, scene: c.scene })),
      { name: 'planes apart, the nearer drawn first', scene: planesApart(true) },
      { name: 'planes apart, the farther drawn first', scene: planesApart(false) },
    ]),
    pictureCheck({ id: 'picture', title: 'The picture', scene, t: 0.8, options: view, allowed: 0,
      compared: "the lab's teapots drawn by your raster stage against the reference's" }),
  ],
};

