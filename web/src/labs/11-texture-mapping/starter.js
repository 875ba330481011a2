// Lab 11: Texture mapping. The raster stage looks up a texture at
// every pixel: texture coordinates interpolated perspective-correctly,
// the texture sampled nearest or bilinear, coordinates outside [0, 1]
// wrapped by repeat or clamp.
//
// Coverage and the depth test are given (Labs 6 and 7), in the
// coverage.js tab: drawTriangles calls setUp once per triangle and
// shadePixel for every pixel it draws, with the screen's barycentrics
// l0, l1, l2 of corners a, b, c. Yours: the perspective-correct
// weights, wrap and index, nearest and bilinear, and the whole turns
// a repeating texture can lose.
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
  // The corners' texture coordinates. TODO: with a repeating texture,
  // take the same whole turns off all three first (see "Coordinates
  // near 10 000").
  ua = uvs[2 * a], ub = uvs[2 * b], uc = uvs[2 * c];
  va = uvs[2 * a + 1], vb = uvs[2 * b + 1], vc = uvs[2 * c + 1];
  sample = texture.filter === 'nearest' ? nearest : bilinear;
}

/** The texel at the pixel whose screen barycentrics are l0, l1, l2, lit, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  const light = frame.colors;
  // TODO: the perspective-correct weights of a, b and c at this centre
  // (they sum to 1). These are the screen-space ones.
  const k0 = l0, k1 = l1, k2 = l2;
  sample(frame.texture, k0 * ua + k1 * ub + k2 * uc, k0 * va + k1 * vb + k2 * vc, texel);
  out[0] = texel[0] * (k0 * light[3 * a] + k1 * light[3 * b] + k2 * light[3 * c]);
  out[1] = texel[1] * (k0 * light[3 * a + 1] + k1 * light[3 * b + 1] + k2 * light[3 * c + 1]);
  out[2] = texel[2] * (k0 * light[3 * a + 2] + k1 * light[3 * b + 2] + k2 * light[3 * c + 2]);
}

// A coordinate into [0, 1]. TODO: its fraction for 'repeat' (for
// negative u too), the nearer edge for 'clamp'.
function wrap(u, mode) {
  return u;
}

// A texel number back into 0 .. n-1. TODO: around for 'repeat', the
// edge texel for 'clamp'.
function index(i, n, mode) {
  return i;
}

// TODO: the texel that holds (u, v) into out (r, g, b in 0..1), with
// add(clear(out), texel, 1).
function nearest(t, u, v, out) {
  return clear(out);
}

// TODO: the four texels whose centres surround (u, v), each added to
// out with its bilinear weight.
function bilinear(t, u, v, out) {
  return clear(out);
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
