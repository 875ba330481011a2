// Lab 9, Clipping (the paper's A9): the screen stage. Cohen-Sutherland's
// outcodes reject whole triangles and pick the planes the rest cross;
// Sutherland-Hodgman cuts those against each plane, the near plane above all,
// so that nothing behind the eye is ever divided by its w. The checks draw the
// near-plane and far-off-screen hard cases of the pipeline's own suite
// (web/src/labs/hard-case-scenes.js) with the student's stage and the reference's.
import { closePicturesFinding, between, pictureFinding, show, type Check, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import { pictureCheck } from '../scene-checks';
import type { Edit, LabRunner } from '../lab-runner';
import type { LabScene, Vec3 } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { loadHardCase, worstCase } from '../hard-case-checks';
import { FAR_OFF_SCREEN, NEAR_PLANE, viewScene, type Scene } from '../hard-case-scenes.js';
import { firstFew } from '../../engine/words';

/** Cubes going round the eye, close enough that the near plane cuts each as it passes. */
const scene: LabScene = {
  shape: 'cube',
  objects: Array.from({ length: 9 }, (_, i) => {
    const a = (2 * Math.PI * i) / 9;
    return {
      scale: [0.34, 0.34, 0.34] as Vec3,
      translate: [1.3 * Math.sin(a), 0.22 * Math.cos(3 * a), -1.3 * Math.cos(a)] as Vec3,
      spin: [25 + 6 * i, 40 - 7 * i, 0] as Vec3,
      orbit: [0, 12, 0] as Vec3,
    };
  }),
};

// The near plane at 0.9: a cube's centre passes 1.3 from the eye, its nearest
// corner 0.71.
const view: Options = {
  shading: 'flat',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 0.15, 0], target: [0, 0, -3], fovY: 75, near: 0.9, far: 12 },
};

// A float's rounding in the projection may move a vertex to the next 1/256
// pixel, and an edge over a pixel centre.
const ALLOWED = 2;
const WIRE: Options = { shading: 'wireframe' };
const FLAT: Options = { shading: 'flat' };

interface Case {
  name: string;
  scene: Scene;
}

const soup = (points: number[][]) => ({ points, indices: points.map((_, i) => i) });
// An orthographic camera has w = 1 everywhere: nothing is behind the eye, but the
// near plane, z = -w in clip space, cuts as it does in perspective.
const ORTHOGRAPHIC = { projection: 'orthographic' as const, orthoHeight: 5 };
const nearPlaneCases = (): Case[] =>
  Object.entries(NEAR_PLANE).flatMap(([name, points]) => [
    { name, scene: viewScene(soup(points)) },
    { name: `${name}, orthographic`, scene: viewScene(soup(points), ORTHOGRAPHIC) },
  ]);

/**
 * Each case drawn whole after the student's screen stage and after the reference's.
 * `edit`, when given, changes the draw list both hand on before they are drawn.
 */
function casePictures(
  id: string,
  title: string,
  what: string,
  cases: () => Case[],
  options: Options,
  edit?: Edit,
): Check {
  return {
    id,
    title,
    run(runner): Finding {
      const results = cases().map(({ name, scene: s }) => {
        loadHardCase(runner, s, options);
        const yours = runner.run(true, 'raster', edit),
          reference = runner.run(false, 'raster', edit);
        const finding = pictureFinding(name, s.width, s.height, yours.pixels, reference.pixels, ALLOWED);
        return {
          name,
          finding: finding.pass || options.shading !== 'wireframe' ? finding : withOutline(runner, s, finding, edit),
        };
      });
      return worstCase(
        `your picture of each of ${results.length} ${what} against the reference's (the pictures: the case that differs most)`,
        results,
      );
    },
  };
}

/**
 * A wireframe that differs, told apart: drawn filled, the same polygons cover the
 * same pixels when only their inner edges differ, and other pixels when their
 * outline does.
 */
function withOutline(runner: LabRunner, s: Scene, wire: Finding, edit?: Edit): Finding {
  loadHardCase(runner, s, FLAT);
  const yours = runner.run(true, 'raster', edit).pixels,
    reference = runner.run(false, 'raster', edit).pixels;
  let outside = 0;
  for (let p = 0; p < s.width * s.height; p++) if (covered(yours, p) !== covered(reference, p)) outside++;
  const which =
    outside > ALLOWED
      ? `the outline differs: ${outside} pixels are inside your polygons and not the reference's, or the other way round`
      : "the outline is the reference's: only the inner edges differ, the polygon cut into other triangles";
  return { ...wire, detail: `${wire.detail}; ${which}`, numbers: { ...wire.numbers, outlineDiffering: outside } };
}

/** Whether pixel p of a picture on the hard cases' black background is drawn on. */
const covered = (rgba: Uint8ClampedArray, p: number) => rgba[4 * p] + rgba[4 * p + 1] + rgba[4 * p + 2] > 0;

/**
 * Draws each cut polygon as one fan from its top corner (the least y, then the
 * least x, on the snapped screen), so that a wireframe shows the polygon's outline
 * and the same inner edges whichever triangulation the stage chose: any walk that
 * starts at another corner makes the same polygon, and passes. The triangles of one
 * list triangle are a convex polygon's triangulation when their n distinct corners
 * make n - 2 of them; any other group is drawn as it was handed on.
 */
const ONE_FAN_EACH: Edit = {
  after: 'screen',
  edit(frame) {
    const { drawTris, drawIds, screenXY } = frame;
    const groups = new Map<number, number[][]>();
    for (let k = 0; k < drawIds.length; k++) {
      const triangle = [drawTris[3 * k], drawTris[3 * k + 1], drawTris[3 * k + 2]];
      const group = groups.get(drawIds[k]);
      if (group) group.push(triangle);
      else groups.set(drawIds[k], [triangle]);
    }
    const tris: number[] = [],
      ids: number[] = [];
    for (const [id, triangles] of groups) {
      for (const triangle of fanOf(triangles, screenXY) ?? triangles) {
        tris.push(...triangle);
        ids.push(id);
      }
    }
    frame.setDrawCount(ids.length);
    frame.drawTris.set(tris);
    frame.drawIds.set(ids);
  },
};

/** The fan from the top corner of the convex polygon `triangles` cover, in their winding; null when they are not one. */
function fanOf(triangles: number[][], xy: Int32Array): number[][] | null {
  const corners: number[] = [];
  const seen = new Set<string>();
  for (const v of triangles.flat()) {
    const at = `${xy[2 * v]},${xy[2 * v + 1]}`;
    if (!seen.has(at)) corners.push(v);
    seen.add(at);
  }
  if (corners.length - 2 !== triangles.length) return null;
  const x = (v: number) => xy[2 * v],
    y = (v: number) => xy[2 * v + 1];
  const cx = corners.reduce((sum, v) => sum + x(v), 0) / corners.length;
  const cy = corners.reduce((sum, v) => sum + y(v), 0) / corners.length;
  corners.sort((a, b) => Math.atan2(y(a) - cy, x(a) - cx) - Math.atan2(y(b) - cy, x(b) - cx));
  // Round in the winding of the stage's own first triangle.
  const area = (a: number, b: number, c: number) => (x(b) - x(a)) * (y(c) - y(a)) - (y(b) - y(a)) * (x(c) - x(a));
  const [a, b, c] = triangles[0];
  if (Math.sign(area(corners[0], corners[1], corners[2])) !== Math.sign(area(a, b, c))) corners.reverse();
  const top = corners.reduce(
    (best, v, i) => (y(v) < y(corners[best]) || (y(v) === y(corners[best]) && x(v) < x(corners[best])) ? i : best),
    0,
  );
  const ring = [...corners.slice(top), ...corners.slice(0, top)];
  return ring.slice(1, -1).map((v, i) => [ring[0], v, ring[i + 2]]);
}

/** A floor of quads from beside the eye to far ahead and behind it: the near plane cuts every line that runs past the eye. */
function floorCase(): Case {
  const points: number[][] = [];
  const at = (i: number, j: number) => [-6 + 2 * i, -0.8, 4 - 2 * j];
  for (let i = 0; i < 6; i++)
    for (let j = 0; j < 6; j++) {
      const [a, b, c, d] = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
      points.push(a, b, c, a, c, d);
    }
  return { name: 'a floor running under and behind the eye', scene: viewScene(soup(points)) };
}

/**
 * Triangles crossing the near plane with a red, a green and a blue corner,
 * Gouraud shaded: a vertex clipping makes takes its colour by the same t as
 * its position, or the blend shows it.
 */
function attributes(runner: LabRunner): Finding {
  const points = [
    ...NEAR_PLANE['crossing near'],
    ...NEAR_PLANE['two vertices behind'],
    ...NEAR_PLANE['a vertex at w = 0'],
    [-3, 1.2, -4],
    [1.5, 2, 2],
    [0.4, -1.5, -0.5],
  ];
  const colors = new Float32Array(
    points.flatMap(
      (_, i) =>
        [
          [1, 0.1, 0.1],
          [0.1, 1, 0.1],
          [0.1, 0.2, 1],
        ][i % 3],
    ),
  );
  const s = viewScene(soup(points));
  loadHardCase(runner, s, { shading: 'gouraud' }, colors);
  const yours = runner.run(true, 'raster'),
    reference = runner.run(false, 'raster');
  const compared = `your picture of 4 triangles crossing the near plane, each corner its own colour, Gouraud shaded, against the reference's`;
  return closePicturesFinding(compared, s.width, s.height, yours.pixels, reference.pixels, 1, ALLOWED);
}

/**
 * Seeded triangles in and around the view volume: some wholly beyond one plane,
 * some wide or tall enough to have corners beyond both sides, or beyond the top
 * and the bottom (which no single plane rejects). Which list triangles your
 * stage hands on, against those the reference does.
 */
function outcodes(runner: LabRunner): Finding {
  const random = seeded(901);
  const points: number[][] = [];
  for (let t = 0; t < 60; t++) {
    const z = -between(random, 0.3, 140),
      spread = 1.6 * -z;
    // Every third triangle is wide, every third after it tall: past 0.77 |z| a corner is beyond a side.
    const wide = t % 3 === 1 ? 2.2 : 0.6,
      tall = t % 3 === 2 ? 1.8 : 0.6;
    const cx = between(random, -spread, spread) / (wide > 1 ? 4 : 1),
      cy = between(random, -spread, spread) / (tall > 1 ? 4 : 1);
    for (let k = 0; k < 3; k++)
      points.push([
        cx + between(random, -wide, wide) * -z,
        cy + between(random, -tall, tall) * -z,
        z + between(random, -2, 2),
      ]);
  }
  const s = viewScene(soup(points));
  loadHardCase(runner, s, FLAT);
  const handedOn = (student: boolean) => {
    let drawn: number[] = [];
    runner.run(student, 'screen', {
      after: 'screen',
      edit: (frame) => (drawn = [...new Set(frame.drawIds)].sort((a, b) => a - b)),
    });
    return drawn;
  };
  const yours = handedOn(true),
    reference = handedOn(false);
  const extra = yours.filter((t) => !reference.includes(t)),
    missing = reference.filter((t) => !yours.includes(t));
  const compared = `the list triangles your screen stage hands on to be drawn against those the reference does, 60 seeded triangles in and around the view volume (the reference rejects a triangle when all three outcodes share a bit)`;
  const numbers = { yours: yours.length, reference: reference.length, extra: extra.length, missing: missing.length };
  if (!extra.length && !missing.length)
    return { pass: true, compared, detail: `the same ${reference.length} of 60 triangles`, numbers };
  const some = (ts: number[]) =>
    firstFew(
      ts.map((t) => `${t} (${corners(points, t)})`),
      6,
    );
  const parts = [];
  if (missing.length) parts.push(`you dropped ${missing.length} the reference draws: ${some(missing)}`);
  if (extra.length) parts.push(`you kept ${extra.length} wholly outside one plane: ${some(extra)}`);
  return { pass: false, compared, detail: parts.join('; '), numbers };
}

const corners = (points: number[][], t: number) =>
  points
    .slice(3 * t, 3 * t + 3)
    .map((p) => `(${p.map(show).join(', ')})`)
    .join(' ');

export default defineLab({
  number: 9,
  title: 'Clipping',
  paper: 'A9',
  summary:
    'The screen stage: Cohen-Sutherland outcodes to reject and sort, Sutherland-Hodgman to cut at the near plane and the guard band.',
  scene,
  view,
  stages: ['screen'],
  checks: [
    casePictures(
      'near-plane',
      'Cut at the near plane, not dropped',
      'near-plane hard cases (one triangle each, seen from the origin)',
      nearPlaneCases,
      FLAT,
    ),
    casePictures(
      'behind-the-eye',
      'Nothing from behind the eye',
      'near-plane hard cases and a floor under the eye, in wireframe, each cut polygon drawn as one fan from its top corner (so that its outline counts, not how you triangulated it)',
      () => [...nearPlaneCases(), floorCase()],
      WIRE,
      ONE_FAN_EACH,
    ),
    { id: 'attributes', title: 'Colours on the cut', run: attributes },
    { id: 'outcodes', title: 'Outcodes: whole triangles rejected', run: outcodes },
    casePictures(
      'guard-band',
      'Far off screen: the guard band',
      'triangles with corners up to 10^7 pixels off screen',
      () => Object.entries(FAR_OFF_SCREEN).map(([name, s]) => ({ name, scene: s })),
      FLAT,
    ),
    pictureCheck({
      id: 'picture',
      title: 'The picture',
      scene,
      t: 2.4,
      options: view,
      allowed: 12,
      compared:
        "the lab's cubes going round the eye, cut by the near plane, drawn after your screen stage, against the reference's",
    }),
  ],
});
