// Lab 6, Triangle rasterization (the paper's A6): a DDA scanline rasterizer, the
// raster stage, checked against the reference's own DDA. Triangles are drawn one
// per frame, so that each one's pixels can be told apart: what the student's
// stage covers against what the reference covers, triangle by triangle, and on
// meshes how many triangles covered each pixel (a fill rule covers each once).
import { between, pictureFinding, type Check, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import { pictureCheck } from '../scene-checks';
import type { LabRunner } from '../lab-runner';
import type { LabScene } from '../../engine/lab-scene';
import type { Options } from '../../engine/options';
import { H, W, cornersText, countPicture, coverage, loadTriangles, type Mask, type Tri } from '../raster-checks';

const scene: LabScene = { shape: 'teapot', objects: [{ scale: [0.9, 0.9, 0.9], spin: [0, 30, 0] }] };

const view: Options = {
  shading: 'flat',
  raster: 'dda',
  zbuffer: false,
  cull: true,
  camera: { eye: [0, 1.4, 4.2], target: [0, 0.2, 0] },
};

// Float rounding: the reference's DDA steps in float; one in doubles may put a
// centre that lies within 1e-5 pixel of an edge on its other side.
const ALLOWED = 2;
const FLAT: Options = { raster: 'dda', zbuffer: false };

/** Pixels one mask covers and the other does not. */
function difference(yours: Mask, reference: Mask): { extra: number; missing: number } {
  let extra = 0,
    missing = 0;
  for (let p = 0; p < yours.length; p++) {
    if (yours[p] > reference[p]) extra++;
    else if (yours[p] < reference[p]) missing++;
  }
  return { extra, missing };
}

/** Each triangle alone, the student's pixels against the reference's; the worst one in the report and its pictures. */
function perTriangle(id: string, title: string, what: string, tris: () => { tri: Tri; name?: string }[]): Check {
  return {
    id,
    title,
    run(runner): Finding {
      const cases = tris();
      loadTriangles(
        runner,
        cases.map((c) => c.tri),
        FLAT,
      );
      let total = 0;
      let worst: { t: number; extra: number; missing: number; yours: Mask; reference: Mask } | null = null;
      cases.forEach((_, t) => {
        const yours = coverage(runner, true, t),
          reference = coverage(runner, false, t);
        const d = difference(yours, reference);
        total += d.extra + d.missing;
        if (d.extra + d.missing > (worst ? worst.extra + worst.missing : 0)) worst = { t, ...d, yours, reference };
      });
      const compared = `the pixels your raster stage covers against the reference's, each of ${cases.length} ${what} drawn alone in a ${W}x${H} framebuffer`;
      if (!worst)
        return {
          pass: true,
          compared,
          detail: "every triangle covers the same pixels as the reference's",
          numbers: { differing: 0, triangles: cases.length },
        };
      const { t, extra, missing, yours, reference } = worst;
      const c = cases[t];
      const name = c.name ? `${c.name}, ` : '';
      return {
        ...pictureFinding(compared, W, H, countPicture(yours), countPicture(reference), ALLOWED),
        pass: total <= ALLOWED,
        detail: `${total} pixels differ in all (allowed ${ALLOWED}); the most in triangle ${t} (${name}corners ${cornersText(c.tri)}): yours covers ${extra} pixels the reference does not and misses ${missing} it covers (the pictures: that triangle alone)`,
        numbers: { differing: total, allowed: ALLOWED, triangles: cases.length, worst: t, extra, missing },
      };
    },
  };
}

/** A mesh drawn triangle by triangle: how many triangles covered each pixel, the student's against the reference's. */
function sharedEdges(runner: LabRunner): Finding {
  const tris = meshes();
  loadTriangles(runner, tris, FLAT);
  const counts = [new Uint8Array(W * H), new Uint8Array(W * H)];
  for (let t = 0; t < tris.length; t++) {
    [true, false].forEach((student, k) => {
      coverage(runner, student, t).forEach((v, p) => {
        counts[k][p] += v;
      });
    });
  }
  const [yours, reference] = counts;
  let twice = 0,
    gaps = 0,
    outside = 0,
    moreThanReference = 0;
  for (let p = 0; p < yours.length; p++) {
    if (yours[p] > 1) twice++;
    if (yours[p] === 0 && reference[p] > 0) gaps++;
    if (yours[p] > 0 && reference[p] === 0) outside++;
    if (yours[p] !== reference[p]) moreThanReference++;
  }
  const compared = `how many triangles cover each pixel, the triangles of a fan and of a grid that share their edges drawn one by one, yours against the reference's (grey once, red more than once)`;
  const finding = pictureFinding(compared, W, H, countPicture(yours), countPicture(reference), 0);
  const pass = twice === 0 && moreThanReference <= ALLOWED;
  const detail = pass
    ? `every pixel inside the meshes is covered exactly once, as the reference covers it`
    : `${twice} pixels are covered by two triangles (double hits on shared edges: the fill rule), ${gaps} pixels inside are covered by none (cracks), ${outside} outside the meshes are covered (a row or a column past an edge); ${moreThanReference} pixels differ from the reference's counts (allowed ${ALLOWED})`;
  return {
    ...finding,
    pass,
    detail,
    numbers: { twice, gaps, outside, differing: moreThanReference, allowed: ALLOWED },
  };
}

/**
 * A fan of 10 triangles round an off-grid centre, and a grid of 3 x 2 quads split
 * in two whose left side runs down a column of centres and whose middle and bottom
 * rows of corners lie on rows of centres, level: there a span or a row off by one
 * covers a centre twice or leaves it out.
 */
function meshes(): Tri[] {
  const random = seeded(602);
  const cx = 24.37,
    cy = 31.81,
    tris: Tri[] = [];
  const ring = Array.from({ length: 10 }, (_, k) => {
    const a = (2 * Math.PI * k) / 10 + between(random, -0.2, 0.2),
      r = between(random, 14, 20);
    return [cx + r * Math.cos(a), cy + r * Math.sin(a)];
  });
  ring.forEach((p, k) => {
    tris.push([cx, cy, ...p, ...ring[(k + 1) % ring.length]]);
  });
  const x0 = 50.5,
    y0 = 8.5,
    dx = 13.75,
    dy = 24;
  const at = (i: number, j: number) => [
    x0 + i * dx + (i % 2) * (j % 2) * 2.125,
    y0 + j * dy + (j === 0 ? (i % 2) * 1.5 : 0),
  ];
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 2; j++) {
      const [a, b, c, d] = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
      tris.push([...a, ...b, ...c], [...a, ...c, ...d]);
    }
  return tris;
}

/** Seeded triangles of every size and shape, some wound each way. */
function randomTriangles(): { tri: Tri }[] {
  const random = seeded(601);
  return Array.from({ length: 24 }, () => {
    const size = between(random, 2, 40);
    const cx = between(random, 4, W - 4),
      cy = between(random, 4, H - 4);
    const tri = [0, 1, 2].flatMap(() => [cx + between(random, -size, size) / 2, cy + between(random, -size, size) / 2]);
    return { tri };
  });
}

/** The cases a scanline rasterizer gets wrong first. */
function hardCases(): { tri: Tri; name: string }[] {
  return [
    { name: 'a flat top on a row of pixel centres', tri: [10.5, 6.5, 30.5, 6.5, 20.25, 20.75] },
    { name: 'a flat bottom on a row of pixel centres', tri: [40.25, 4.125, 30.5, 18.5, 52.5, 18.5] },
    { name: 'a vertical left edge through pixel centres', tri: [60.5, 4.5, 60.5, 24.5, 75.75, 14.25] },
    { name: 'a vertical right edge through pixel centres', tri: [90.5, 4.5, 90.5, 24.5, 79.25, 14.25] },
    // Slopes of 1, -4 and -1/4, exact in float: the top-left rule alone decides its centres on edges.
    { name: 'corners on pixel centres', tri: [8.5, 30.5, 20.5, 42.5, 4.5, 46.5] },
    { name: 'a sliver thinner than a pixel', tri: [25.1, 28.3, 60.9, 33.6, 25.3, 29.1] },
    { name: 'a tiny triangle round a pixel centre', tri: [70.3, 40.3, 70.8, 40.4, 70.5, 40.9] },
    { name: 'a tiny triangle between centres', tri: [80.6, 40.6, 80.9, 40.6, 80.7, 40.9] },
    { name: 'a tall thin one', tri: [88.2, 27.1, 89.9, 62.8, 88.9, 62.9] },
    { name: 'the middle corner level with the top', tri: [30.25, 46.5, 44.75, 46.5, 36.5, 60.25] },
    { name: 'a long edge, a short one above', tri: [48.125, 44.875, 66.375, 47.625, 50.5, 62.375] },
  ];
}

/** Triangles crossing every side of the framebuffer, one corner far out in the guard band. */
function acrossTheEdges(): { tri: Tri; name: string }[] {
  return [
    { name: 'across the left side', tri: [-30.5, 10.25, 20.75, 20.5, 8.25, 40.5] },
    { name: 'across the right side', tri: [80.5, 12.5, 140.25, 30.75, 84.5, 50.25] },
    { name: 'across the top', tri: [30.5, -25.5, 50.25, 20.5, 20.75, 15.25] },
    { name: 'across the bottom', tri: [60.5, 40.5, 75.25, 120.5, 50.5, 55.75] },
    { name: 'over a corner', tri: [-20.5, -20.5, 30.5, 5.25, 5.5, 30.25] },
    { name: 'over the whole framebuffer', tri: [-100.5, -100.5, 300.25, -20.5, -20.5, 300.75] },
  ];
}

export default defineLab({
  number: 6,
  title: 'Triangle rasterization',
  paper: 'A6',
  summary: 'The raster stage as a DDA scanline rasterizer: pixel centres, the fill rule, spans cut at the framebuffer.',
  scene,
  view,
  stages: ['raster'],
  checks: [
    perTriangle('coverage', 'Coverage', 'seeded triangles of every size', randomTriangles),
    { id: 'shared-edges', title: 'Shared edges covered once', run: sharedEdges },
    perTriangle('hard-cases', 'The hard cases', 'hard cases (named in the report)', hardCases),
    perTriangle(
      'framebuffer-edges',
      'Cut at the framebuffer',
      'triangles reaching past the framebuffer',
      acrossTheEdges,
    ),
    pictureCheck({
      id: 'picture',
      title: 'The picture',
      scene,
      t: 1.1,
      options: view,
      allowed: 12,
      compared: "the lab's teapot, flat shaded, drawn by your raster stage against the reference's DDA",
    }),
  ],
});
