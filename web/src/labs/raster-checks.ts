// What the raster labs' checks share: triangles given in pixels, drawn straight
// on by an orthographic camera one pixel to the world unit, and drawn one at a
// time when a check must tell each triangle's pixels apart.
import { show } from './lab-check';
import type { Edit, LabRunner } from './lab-runner';
import { IDENTITY, setPose } from '../engine/lab-scene';
import type { Options } from '../engine/options';
import { screenScene, type Scene } from './hard-case-scenes.js';
import { seeded } from './seeded.js';

export const W = 96,
  H = 64;
/** A triangle's corners in pixels, y down: x0 y0 x1 y1 x2 y2, or with a depth each, x0 y0 z0 ... (larger z nearer the eye). */
export type Tri = number[];
/** Pixels of the framebuffer, 1 where covered. */
export type Mask = Uint8Array;

/**
 * Loads triangles as a mesh seen straight on, so a corner at pixel (x, y) lands
 * there; with `colours`, one r g b per triangle. Culling off: both windings drawn.
 */
export function loadTriangles(runner: LabRunner, tris: Tri[], options: Options, colours?: number[][]): void {
  const per = tris[0].length / 3; // 2 or 3 numbers per corner
  const corner = (t: Tri, k: number) => [t[per * k] - W / 2, H / 2 - t[per * k + 1], per === 3 ? t[3 * k + 2] : 0];
  const positions = new Float32Array(tris.flatMap((t) => [0, 1, 2].flatMap((k) => corner(t, k))));
  const indices = Uint32Array.from({ length: positions.length / 3 }, (_, i) => i);
  const colors = colours && new Float32Array(colours.flatMap((c) => [...c, ...c, ...c]));
  runner.core.loadMesh({ positions, indices, colors });
  setPose(runner.core, 0, IDENTITY); // loading centred the mesh: put it back where it was given
  runner.set({
    width: W,
    height: H,
    shading: 'flat',
    cull: false,
    debug: 'none',
    background: [0, 0, 0],
    camera: {
      eye: [0, 0, 10],
      target: [0, 0, 0],
      up: [0, 1, 0],
      projection: 'orthographic',
      orthoHeight: H,
      near: 1,
      far: 20,
    },
    ...options,
  });
}

/** Keeps only list triangle t among those the screen stage handed on. */
export function only(t: number): Edit {
  return {
    after: 'screen',
    edit(frame) {
      const i = frame.drawIds.indexOf(t);
      if (i < 0) return frame.setDrawCount(0);
      const corners = frame.drawTris.slice(3 * i, 3 * i + 3);
      frame.setDrawCount(1);
      frame.drawTris.set(corners);
      frame.drawIds[0] = t;
    },
  };
}

/** What triangle t covers, drawn alone: with the student's raster stage or the reference's. */
export function coverage(runner: LabRunner, student: boolean, t: number): Mask {
  const { pixels } = runner.run(student, 'raster', only(t));
  const mask = new Uint8Array(W * H);
  for (let p = 0; p < mask.length; p++) mask[p] = pixels[4 * p] | pixels[4 * p + 1] | pixels[4 * p + 2] ? 1 : 0;
  return mask;
}

/** Counts per pixel as a picture: none dark, one grey, more red. */
export function countPicture(counts: Uint8Array): Uint8ClampedArray {
  const rgba = new Uint8ClampedArray(4 * counts.length);
  for (let p = 0; p < counts.length; p++) {
    const [r, g, b] = counts[p] === 0 ? [16, 18, 22] : counts[p] === 1 ? [150, 158, 170] : [255, 64, 64];
    rgba.set([r, g, b, 255], 4 * p);
  }
  return rgba;
}

export function cornersText(t: Tri): string {
  const per = t.length / 3;
  return [0, 1, 2]
    .map(
      (k) =>
        `(${t
          .slice(per * k, per * k + per)
          .map(show)
          .join(', ')})`,
    )
    .join(' ');
}

/** A tilted quad as two triangles, and a triangle on the same plane drawn after them: ties, which the first drawn keeps. */
export function coplanarQuad(): Tri[] {
  const plane = (x: number, y: number) => [x, y, 0.05 * x - 0.04 * y - 1];
  return [
    [...plane(12.5, 8.5), ...plane(84.5, 12.5), ...plane(80.5, 56.5)],
    [...plane(12.5, 8.5), ...plane(80.5, 56.5), ...plane(16.5, 54.5)],
    [...plane(30.25, 18.75), ...plane(70.5, 28.25), ...plane(36.75, 50.5)],
  ];
}

// Steps of one odd and one even coordinate, and f + g an odd multiple of 1/256 (f's
// fraction even, g's odd): then C is 128 times an odd number, and needs all its bits.
const STEPS = [
  [1, 2],
  [2, 1],
  [3, 2],
  [2, 3],
  [1, 4],
  [4, 1],
  [3, 4],
  [4, 3],
];
/** Six colours far apart, one a triangle, so that a picture shows which triangle won each pixel. */
export const TRIANGLE_COLOURS = [
  [0.9, 0.35, 0.3],
  [0.35, 0.8, 0.4],
  [0.35, 0.55, 0.95],
  [0.95, 0.8, 0.3],
  [0.75, 0.45, 0.9],
  [0.3, 0.85, 0.85],
];

/**
 * Pairs of triangles that share a long edge through a line of pixel centres, on a
 * w x h target: the edge runs through a centre p in the direction D, a step of whole
 * pixels, so every centre p + k D on the screen lies exactly on it, and its corners
 * lie p - f D and p + g D away, f and g some 300 to 800 plus a fraction, in
 * 1/256: off the pixel grid, up to 4,000 pixels off the screen. There the edge form
 * A x + B y + C has C = p x (b - a), a multiple of 128 (in 1/256 pixel) of 2^32 to 2^35:
 * a float keeps 24 bits of it, and then a centre on the edge, where E is exactly 0,
 * falls on either side. The third corners lie a few pixels to either side of p.
 * The two of a pair are wound opposite ways, each its own colour, the second
 * nearer, so a centre both take shows the second's; which is drawn first, the one
 * left of the edge or the one right of it, is drawn at random. Pair k lies at depth
 * k / 8 (orthographic: z towards the eye).
 */
export function offGridPairs(
  seed: number,
  pairs: number,
  w: number,
  h: number,
): { scene: Scene; colours: Float32Array } {
  const random = seeded(seed);
  // 300 to 800 steps and a fraction: an even multiple of 1/256, or (odd) an odd one.
  const far = (odd: boolean) =>
    300 + Math.floor(random() * 500) + (2 * Math.floor(random() * 127) + (odd ? 1 : 2)) / 256;
  const points: number[][] = [],
    colours: number[] = [];
  for (let k = 0; k < pairs; k++) {
    const p = [Math.floor(w * (0.15 + 0.7 * random())) + 0.5, Math.floor(h * (0.15 + 0.7 * random())) + 0.5];
    const [dx, dy] = STEPS[Math.floor(random() * STEPS.length)],
      D = [random() < 0.5 ? -dx : dx, dy];
    const f = far(false),
      g = far(true);
    const a = p.map((v, i) => v - f * D[i]),
      b = p.map((v, i) => v + g * D[i]);
    const length = Math.hypot(D[0], D[1]),
      normal = [-D[1] / length, D[0] / length];
    const along = 6 * random() - 3;
    const side = (sign: number) =>
      p.map((v, i) => Math.round(256 * (v + (along * D[i]) / length + sign * (2 + 4 * random()) * normal[i])) / 256);
    const first = random() < 0.5 ? 1 : -1;
    const [c1, c2] = [side(first), side(-first)],
      z = k / 8;
    points.push([...a, z], [...b, z], [...c1, z], [...a, z + 1 / 16], [...b, z + 1 / 16], [...c2, z + 1 / 16]);
    for (const c of [TRIANGLE_COLOURS[(2 * k) % 6], TRIANGLE_COLOURS[(2 * k + 1) % 6]]) colours.push(...c, ...c, ...c);
  }
  return { scene: screenScene({ points, indices: points.map((_, i) => i) }, w, h), colours: new Float32Array(colours) };
}
