// The scenes the raster tests draw, on the real module through EaselCore.
//
// Most use an orthographic camera that maps world units to pixels: a 64 x 64
// target, the eye at (32, 32, 10) looking down -z, 64 units tall. Screen (sx, sy),
// y down, is then world (sx, 64 - sy).
import { EaselCore } from '../../web/src/engine/core';
import type { Options } from '../../web/src/engine/options';
import { loadModule } from './module';

export const W = 64,
  H = 64;
export let core: EaselCore;

export async function init() {
  core = new EaselCore(await loadModule());
}

export const ORTHO = {
  eye: [32, 32, 10],
  target: [32, 32, 0],
  up: [0, 1, 0],
  projection: 'orthographic' as const,
  orthoHeight: 64,
  near: 1,
  far: 20,
};

export function setup(o: Options = {}) {
  core.set({
    width: W,
    height: H,
    shading: 'flat',
    raster: 'halfspace',
    zbuffer: true,
    cull: false,
    debug: 'none',
    camera: ORTHO,
    ...o,
  });
}

/** A mesh given in screen pixels (x, y down, z towards the eye), placed as given. */
export function loadScreenMesh(points: number[][], indices: number[], uvs?: number[][]) {
  core.loadMesh({
    positions: new Float32Array(points.flatMap(([x, y, z = 0]) => [x, H - y, z])),
    indices: new Uint32Array(indices),
    uvs: uvs ? new Float32Array(uvs.flat()) : undefined,
  });
  core.setObjectTransform(0, { translate: [0, 0, 0] }); // no centring: world = what was given
}

/** RGBA8 of pixel (x, y) as one number, R in the low byte. */
export function pixel(rgba: Uint8ClampedArray, x: number, y: number): number {
  const i = 4 * (y * W + x);
  return (rgba[i] | (rgba[i + 1] << 8) | (rgba[i + 2] << 16) | (rgba[i + 3] << 24)) >>> 0;
}

// The debug view 'triangles' colours a triangle by its number in the list: the
// same integer mix as raster/fragment.h.
export function triangleColor(id: number): number {
  let h = Math.imul(id, 0x9e3779b1) >>> 0;
  h = (h ^ (h >>> 15)) >>> 0;
  h = Math.imul(h, 0x85ebca77) >>> 0;
  h = (h ^ (h >>> 13)) >>> 0;
  return (0xff000000 | 0x303030 | (h & 0xcfcfcf)) >>> 0;
}
