// Lab 11: Texture mapping, solved as a student would: the raster stage
// with perspective-correct texture coordinates, nearest and bilinear
// sampling, repeat and clamp. Coverage and the depth test are given
// (./coverage.js).
//
// frame.texture is { texels, width, height, filter, wrap }: texels
// is one Uint32 per texel, RGBA8 with R in the low byte, row by row
// from v = 0; filter is 'nearest' or 'bilinear', wrap 'repeat' or
// 'clamp'. frame.uvs holds u v per vertex; frame.colors the light
// the view stage worked out at each vertex, which the texel is
// multiplied by.
import { drawTriangles } from './coverage.js';

export default function raster(frame) {
  drawTriangles(frame, setUp, shadePixel);
}

// The triangle's corners: their numbers, their 1/w and their texture
// coordinates; the sampler its texture's filter asks for.
let a = 0, b = 0, c = 0;
let wa = 0, wb = 0, wc = 0;
let ua = 0, ub = 0, uc = 0, va = 0, vb = 0, vc = 0;
let sample = nearest;
const texel = [0, 0, 0];

function setUp(frame, ia, ib, ic) {
  const { uvs, texture, screenInvW } = frame;
  a = ia, b = ib, c = ic;
  wa = screenInvW[a], wb = screenInvW[b], wc = screenInvW[c];
  // The corners' texture coordinates, less the whole turns of corner a
  // when the texture repeats: the same picture, with small numbers.
  const repeat = texture.wrap === 'repeat';
  const su = repeat ? Math.floor(uvs[2 * a]) : 0, sv = repeat ? Math.floor(uvs[2 * a + 1]) : 0;
  ua = uvs[2 * a] - su, ub = uvs[2 * b] - su, uc = uvs[2 * c] - su;
  va = uvs[2 * a + 1] - sv, vb = uvs[2 * b + 1] - sv, vc = uvs[2 * c + 1] - sv;
  sample = texture.filter === 'nearest' ? nearest : bilinear;
}

/** The texel at the pixel whose screen barycentrics are l0, l1, l2, lit, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  const light = frame.colors;
  // Perspective-correct: weigh each corner by its 1/w, then rescale.
  const q0 = l0 * wa, q1 = l1 * wb, q2 = l2 * wc;
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;
  sample(frame.texture, k0 * ua + k1 * ub + k2 * uc, k0 * va + k1 * vb + k2 * vc, texel);
  out[0] = texel[0] * (k0 * light[3 * a] + k1 * light[3 * b] + k2 * light[3 * c]);
  out[1] = texel[1] * (k0 * light[3 * a + 1] + k1 * light[3 * b + 1] + k2 * light[3 * c + 1]);
  out[2] = texel[2] * (k0 * light[3 * a + 2] + k1 * light[3 * b + 2] + k2 * light[3 * c + 2]);
}

// A coordinate into [0, 1]: its fraction (floor, so -0.25 gives 0.75),
// or the nearer edge.
function wrap(u, mode) {
  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : u - Math.floor(u);
}

// A texel number back into 0 .. n-1.
function index(i, n, mode) {
  return mode === 'clamp' ? Math.min(Math.max(i, 0), n - 1) : ((i % n) + n) % n;
}

// The texel that holds (u, v): texel i covers [i, i + 1) in texel units.
function nearest(t, u, v, out) {
  const i = index(Math.floor(wrap(u, t.wrap) * t.width), t.width, t.wrap);
  const j = index(Math.floor(wrap(v, t.wrap) * t.height), t.height, t.wrap);
  return add(clear(out), t.texels[j * t.width + i], 1);
}

// The four texels whose centres surround (u, v): centres sit at i + 0.5,
// so the one just left of the point is floor(u * width - 0.5).
function bilinear(t, u, v, out) {
  const x = wrap(u, t.wrap) * t.width - 0.5, y = wrap(v, t.wrap) * t.height - 0.5;
  const x0 = Math.floor(x), y0 = Math.floor(y), fx = x - x0, fy = y - y0;
  const i0 = index(x0, t.width, t.wrap), i1 = index(x0 + 1, t.width, t.wrap);
  const j0 = index(y0, t.height, t.wrap) * t.width, j1 = index(y0 + 1, t.height, t.wrap) * t.width;
  clear(out);
  add(out, t.texels[j0 + i0], (1 - fx) * (1 - fy));
  add(out, t.texels[j0 + i1], fx * (1 - fy));
  add(out, t.texels[j1 + i0], (1 - fx) * fy);
  return add(out, t.texels[j1 + i1], fx * fy);
}

function clear(out) {
  out[0] = out[1] = out[2] = 0;
  return out;
}

// Adds weight times an RGBA8 texel's colour (0..1, R in the low byte) to out.
function add(out, c, weight) {
  const k = weight / 255;
  out[0] += k * (c & 255);
  out[1] += k * ((c >>> 8) & 255);
  out[2] += k * ((c >>> 16) & 255);
  return out;
}
