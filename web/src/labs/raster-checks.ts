// What the raster labs' checks share: triangles given in pixels, drawn straight
// on by an orthographic camera one pixel to the world unit, and drawn one at a
// time when a check must tell each triangle's pixels apart.
import { show } from '../engine/lab-check';
import type { Edit, LabRunner } from '../engine/lab-runner';
import { IDENTITY, setPose } from '../engine/lab-scene';
import type { SetOptions } from '../engine/protocol';

export const W = 96, H = 64;
/** A triangle's corners in pixels, y down: x0 y0 x1 y1 x2 y2, or with a depth each, x0 y0 z0 ... (larger z nearer the eye). */
export type Tri = number[];
/** Pixels of the framebuffer, 1 where covered. */
export type Mask = Uint8Array;

/**
 * Loads triangles as a mesh seen straight on, so a corner at pixel (x, y) lands
 * there; with `colours`, one r g b per triangle. Culling off: both windings drawn.
 */
export function loadTriangles(runner: LabRunner, tris: Tri[], options: SetOptions, colours?: number[][]): void {
  const per = tris[0].length / 3; // 2 or 3 numbers per corner
  const corner = (t: Tri, k: number) => [t[per * k] - W / 2, H / 2 - t[per * k + 1], per === 3 ? t[3 * k + 2] : 0];
  const positions = new Float32Array(tris.flatMap((t) => [0, 1, 2].flatMap((k) => corner(t, k))));
  const indices = Uint32Array.from({ length: positions.length / 3 }, (_, i) => i);
  const colors = colours && new Float32Array(colours.flatMap((c) => [...c, ...c, ...c]));
  runner.core.loadMesh({ positions, indices, colors });
  setPose(runner.core, 0, IDENTITY); // loading centred the mesh: put it back where it was given
  runner.set({
    width: W, height: H, shading: 'flat', cull: false, debug: 'none', background: [0, 0, 0],
    camera: { eye: [0, 0, 10], target: [0, 0, 0], up: [0, 1, 0], projection: 'orthographic', orthoHeight: H, near: 1, far: 20 },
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
  return [0, 1, 2].map((k) => `(${t.slice(per * k, per * k + per).map(show).join(', ')})`).join(' ');
}
