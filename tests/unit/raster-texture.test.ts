// The raster stage's texturing on the real module: nearest and bilinear filters,
// repeat and clamp wrapping, precision at large uv, perspective-correct
// interpolation, and bump mapping.
import { beforeAll, describe, expect, it } from 'vitest';
import { core, H, init, loadScreenMesh, setup, W } from './raster-scene';

beforeAll(init);

// Textured shading is the texel times the Gouraud-lit intensity. Rendering the same
// scene with a white texture gives that intensity at each pixel, so texel = pixel /
// white-pixel, to within 8-bit rounding.

type Filter = 'nearest' | 'bilinear';
type Wrap = 'repeat' | 'clamp';

interface Tex {
  width: number;
  height: number;
  rgba: Uint8Array;
}

function makeTex(width: number, height: number, f: (i: number, j: number) => number[]): Tex {
  const rgba = new Uint8Array(4 * width * height);
  for (let j = 0; j < height; j++) for (let i = 0; i < width; i++) rgba.set([...f(i, j), 255], 4 * (j * width + i));
  return { width, height, rgba };
}

/** The full-screen quad facing the eye, with uv = uv0 + (x, y) / 64 * (uv1 - uv0) at screen (x, y). */
function loadTexturedQuad(uv0: number[], uv1: number[]) {
  const corners = [
    [0, 0],
    [0, H],
    [W, H],
    [W, 0],
  ];
  loadScreenMesh(
    corners,
    [0, 1, 2, 0, 2, 3],
    corners.map(([x, y]) => [uv0[0] + (x / W) * (uv1[0] - uv0[0]), uv0[1] + (y / H) * (uv1[1] - uv0[1])]),
  );
}

/** The texel colour (0..1) at every pixel: the textured frame over the white-texture frame. */
function texelsSeen(tex: Tex, filter: Filter, wrap: Wrap): (x: number, y: number) => number[] {
  core.set({ shading: 'textured', debug: 'none', texture: { filter, wrap } });
  core.setTexture(tex.rgba, tex.width, tex.height);
  core.render();
  const lit = core.pixels().rgba;
  core.setTexture(new Uint8Array(4 * tex.width * tex.height).fill(255), tex.width, tex.height);
  core.render();
  const white = core.pixels().rgba;
  return (x, y) =>
    [0, 1, 2].map((k) => {
      const w = white[4 * (y * W + x) + k];
      expect(w).toBeGreaterThan(60); // enough light to read the texel back
      return lit[4 * (y * W + x) + k] / w;
    });
}

/** What the sampler should return, written from the definitions: texel centres at half-integers. */
function expectedTexel(tex: Tex, u: number, v: number, filter: Filter, wrap: Wrap): number[] {
  const index = (i: number, n: number) => (wrap === 'repeat' ? ((i % n) + n) % n : Math.min(Math.max(i, 0), n - 1));
  const texel = (i: number, j: number) => {
    const p = 4 * (index(j, tex.height) * tex.width + index(i, tex.width));
    return [0, 1, 2].map((k) => tex.rgba[p + k] / 255);
  };
  if (filter === 'nearest') {
    if (wrap === 'clamp') (u = Math.min(Math.max(u, 0), 1)), (v = Math.min(Math.max(v, 0), 1));
    return texel(Math.floor(u * tex.width), Math.floor(v * tex.height));
  }
  const x = u * tex.width - 0.5,
    y = v * tex.height - 0.5,
    i = Math.floor(x),
    j = Math.floor(y),
    fx = x - i,
    fy = y - j;
  const [a, b, c, d] = [texel(i, j), texel(i + 1, j), texel(i, j + 1), texel(i + 1, j + 1)];
  return [0, 1, 2].map((k) => (a[k] * (1 - fx) + b[k] * fx) * (1 - fy) + (c[k] * (1 - fx) + d[k] * fx) * fy);
}

describe('texture sampling', () => {
  const tex = makeTex(4, 4, (i, j) => [30 + 70 * i, 30 + 70 * j, 240 - 50 * ((i + 2 * j) % 4)]);

  for (const filter of ['nearest', 'bilinear'] as const)
    for (const wrap of ['repeat', 'clamp'] as const)
      it(`${filter}, ${wrap}: the expected texel at every pixel`, () => {
        setup();
        // uv from -0.5 to 1.5: half a texture outside [0, 1] on every side.
        const uv0 = [-0.5, -0.5],
          uv1 = [1.5, 1.5];
        loadTexturedQuad(uv0, uv1);
        const seen = texelsSeen(tex, filter, wrap);
        let worst = 0;
        for (let y = 0; y < H; y++)
          for (let x = 0; x < W; x++) {
            const u = uv0[0] + ((x + 0.5) / W) * (uv1[0] - uv0[0]),
              v = uv0[1] + ((y + 0.5) / H) * (uv1[1] - uv0[1]);
            const want = expectedTexel(tex, u, v, filter, wrap),
              got = seen(x, y);
            for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(got[k] - want[k]));
          }
        expect(worst).toBeLessThan(0.02);
      });

  it('tells the filters and wraps apart at known pixels', () => {
    setup();
    loadTexturedQuad([-0.5, -0.5], [1.5, 1.5]);
    // Pixel (1, 40): u = -0.4531, 1.8 texels left of the texture. Repeat: texel
    // column 2 (u wraps to 0.547); clamp: column 0. Row 40: v = 0.7656, texel row 3.
    const repeat = texelsSeen(tex, 'nearest', 'repeat')(1, 40),
      clamp = texelsSeen(tex, 'nearest', 'clamp')(1, 40);
    expect(repeat[0] * 255).toBeCloseTo(30 + 70 * 2, -0.5);
    expect(clamp[0] * 255).toBeCloseTo(30, -0.5);
    // Pixel (15, 20): u = -0.0156, 0.0625 texel left of the texture's edge, 0.5625
    // left of column 0's centre: bilinear repeat blends column 3 and column 0
    // (wrapping around), clamp gives column 0.
    const br = texelsSeen(tex, 'bilinear', 'repeat')(15, 20),
      bc = texelsSeen(tex, 'bilinear', 'clamp')(15, 20);
    const fx = -0.015625 * 4 + 4 - 0.5 - 3; // weight of column 0 past column 3's centre
    expect(br[0] * 255).toBeCloseTo((1 - fx) * 240 + fx * 30, -0.5);
    expect(bc[0] * 255).toBeCloseTo(30, -0.5);
  });

  it('keeps texel precision at uv near 10^4', () => {
    setup({ width: W, height: H });
    // 1,024 one-texel stripes: pixel x should show texel x. A float at 10^4 has a step
    // of 1/1024, exactly one texel: interpolating u there unshifted would blur the
    // stripes into pairs.
    const stripes = makeTex(1024, 1, (i) => (i % 2 ? [255, 255, 255] : [0, 0, 0]));
    for (const base of [10000, -10000]) {
      loadTexturedQuad([base, 0], [base + W / 1024, 1]);
      const seen = texelsSeen(stripes, 'nearest', 'repeat');
      for (let y = 4; y < H; y += 9)
        for (let x = 0; x < W; x++) expect(seen(x, y)[1], `${base}: ${x},${y}`).toBeCloseTo(x % 2, 1);
    }
  });
});

describe('perspective-correct interpolation', () => {
  it('matches the analytic uv on a plane tilted 60 degrees', () => {
    const theta = (60 * Math.PI) / 180,
      c = Math.cos(theta),
      s = Math.sin(theta);
    // The plane P(a, b) = (a, b cos, -b sin), normal (0, sin, cos): the top recedes.
    // u = (a + 2) / 4, v = (1.5 - b) / 3 over a in [-2, 2], b in [-1.5, 1.5].
    const ab = [
      [-2, -1.5],
      [2, -1.5],
      [2, 1.5],
      [-2, 1.5],
    ];
    core.set({
      width: W,
      height: H,
      shading: 'textured',
      raster: 'halfspace',
      zbuffer: true,
      cull: false,
      debug: 'none',
      camera: { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0], fovY: 60, near: 0.5, far: 50 },
    });
    core.loadMesh({
      positions: new Float32Array(ab.flatMap(([a, b]) => [a, b * c, -b * s])),
      indices: new Uint32Array([0, 1, 2, 0, 2, 3]),
      uvs: new Float32Array(ab.flatMap(([a, b]) => [(a + 2) / 4, (1.5 - b) / 3])),
    });
    core.setObjectTransform(0, { translate: [0, 0, 0] });
    // R = texel column, G = texel row: bilinear and clamped, a texel's value is u * 256 - 0.5.
    const ramp = makeTex(256, 256, (i, j) => [i, j, 128]);
    for (const raster of ['halfspace', 'dda'] as const) {
      core.set({ raster });
      const seen = texelsSeen(ramp, 'bilinear', 'clamp');
      const t = Math.tan(theta / 2);
      let checked = 0,
        worst = 0;
      for (let y = 0; y < H; y++)
        for (let x = 0; x < W; x++) {
          // The eye ray through the pixel centre, met with the plane.
          const d = [((2 * (x + 0.5)) / W - 1) * t, (1 - (2 * (y + 0.5)) / H) * t, -1];
          const hit = (-5 * c) / (s * d[1] + c * d[2]);
          const a = hit * d[0],
            b = (hit * d[1]) / c;
          if (Math.abs(a) > 1.8 || Math.abs(b) > 1.3) continue;
          const [r, g] = seen(x, y);
          const u = (r * 255 + 0.5) / 256,
            v = (g * 255 + 0.5) / 256;
          worst = Math.max(worst, Math.abs(u - (a + 2) / 4), Math.abs(v - (1.5 - b) / 3));
          checked++;
        }
      expect(checked).toBeGreaterThan(500);
      expect(worst, raster).toBeLessThan(0.01);
      console.log(`perspective uv (${raster}): ${checked} pixels, worst error ${worst.toFixed(4)}`);
    }
    // Affine interpolation would be far off: halfway down the quad on screen, v is not 0.5.
    // A point (0, b cos, -b sin) is seen at height b cos / (5 + b sin) on the plane z = -1.
    const yTop = (1.5 * c) / (5 + 1.5 * s),
      yBottom = (-1.5 * c) / (5 - 1.5 * s),
      yMid = (yTop + yBottom) / 2;
    const bMid = (((-5 * c) / (s * yMid - c)) * yMid) / c,
      vMid = (1.5 - bMid) / 3;
    expect(Math.abs(vMid - 0.5)).toBeGreaterThan(0.05);
  });
});

describe('bump mapping', () => {
  /** The full-screen quad (uv 0..1, v down the screen) drawn with the given shading. */
  function shade(shading: 'phong' | 'bump', tex?: Tex): Uint8ClampedArray {
    core.set({ shading, debug: 'none', texture: { filter: 'bilinear', wrap: 'clamp' } });
    if (tex) core.setTexture(tex.rgba, tex.width, tex.height);
    core.render();
    return core.pixels().rgba;
  }
  const green = (rgba: Uint8ClampedArray, x: number, y: number) => rgba[4 * (y * W + x) + 1];

  it('is Phong with the texture as albedo when the height map is flat', () => {
    setup();
    loadTexturedQuad([0, 0], [1, 1]);
    const phong = shade('phong');
    const bump = shade(
      'bump',
      makeTex(8, 8, () => [204, 204, 204]),
    ); // 204 / 255 = 0.8, the material's albedo
    let worst = 0;
    for (let i = 0; i < phong.length; i++) worst = Math.max(worst, Math.abs(phong[i] - bump[i]));
    expect(worst).toBeLessThanOrEqual(1);
  });

  it('tilts the normal away from where the height map rises, along u and along v', () => {
    // The default key light comes from the upper left (towards -x and +y). A surface
    // rising to the right leans its normal left, towards the light: brighter than
    // the mirror image, compared at mirrored pixels (same albedo, opposite slope).
    // v runs down the screen, so a ramp rising with v leans the normal up.
    setup();
    loadTexturedQuad([0, 0], [1, 1]);
    const ramp = [0, 85, 170, 255];
    for (const along of ['u', 'v'] as const) {
      const up = shade(
        'bump',
        makeTex(4, 4, (i, j) => Array(3).fill(ramp[along === 'u' ? i : j])),
      );
      const down = shade(
        'bump',
        makeTex(4, 4, (i, j) => Array(3).fill(ramp[3 - (along === 'u' ? i : j)])),
      );
      for (let k = 24; k < 40; k += 3) {
        const [x, y] = along === 'u' ? [k, 32] : [32, k];
        const [mx, my] = along === 'u' ? [W - 1 - x, y] : [x, H - 1 - y];
        expect(green(up, x, y), `${along} at ${x},${y}`).toBeGreaterThan(green(down, mx, my) + 10);
      }
    }
  });
});
