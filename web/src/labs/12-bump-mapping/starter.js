// Lab 12: Bump mapping. Per-pixel Phong with the normal tilted by the
// slope of a height map, along the surface's +u and +v directions.
//
// Given: coverage and the depth test (Labs 6 and 7), in the
// coverage.js tab, which calls setUp once per triangle and shadePixel
// for every pixel it draws; here, the perspective-correct weights and
// the texture sampler (Lab 11), the Phong model (Lab 10), small vector
// helpers. Yours: which way +v runs on each triangle, the tangent made
// perpendicular to the normal again, the height map's slope, and the
// tilted normal.
//
// frame.heightMap holds one height in [0, 1] per texel of
// frame.texture (same size, same wrap); frame.tangents a unit +u
// direction per vertex, view space, like frame.normals.
import { drawTriangles } from './coverage.js';

export default function raster(frame) {
  drawTriangles(frame, setUp, shadePixel);
}

// How far one height unit per texel tilts the normal (the reference's).
const BUMP_SCALE = 2;

// Scratch vectors, made once.
const P = [0, 0, 0], N = [0, 0, 0], T = [0, 0, 0], B = [0, 0, 0], albedo = [0, 0, 0], slope = [0, 0];
const e1 = [0, 0, 0], e2 = [0, 0, 0], dPdv = [0, 0, 0];

// The triangle's corners: their numbers, their 1/w and their texture
// coordinates; which way +v runs on it.
let a = 0, b = 0, c = 0;
let wa = 0, wb = 0, wc = 0;
let ua = 0, ub = 0, uc = 0, va = 0, vb = 0, vc = 0;
let handedness = 1;

function setUp(frame, ia, ib, ic) {
  const { positions: pos, normals: nrm, tangents: tan, uvs, texture, screenInvW } = frame;
  a = ia, b = ib, c = ic;
  wa = screenInvW[a], wb = screenInvW[b], wc = screenInvW[c];
  const repeat = texture.wrap === 'repeat';
  const su = repeat ? Math.floor(uvs[2 * a]) : 0, sv = repeat ? Math.floor(uvs[2 * a + 1]) : 0;
  ua = uvs[2 * a] - su, ub = uvs[2 * b] - su, uc = uvs[2 * c] - su;
  va = uvs[2 * a + 1] - sv, vb = uvs[2 * b + 1] - sv, vc = uvs[2 * c + 1] - sv;

  // TODO: which way +v runs on this triangle, +1 when along
  // cross(n, t), -1 when against it (see "Which way v runs"). The
  // scratch vectors e1, e2, dPdv are yours to use.
  handedness = 1;
}

/** The lit colour at the pixel whose screen barycentrics are l0, l1, l2, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  const { positions: pos, normals: nrm, tangents: tan, texture } = frame;
  // Perspective-correct weights (Lab 11).
  const q0 = l0 * wa, q1 = l1 * wb, q2 = l2 * wc;
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;
  blend(P, pos, a, b, c, k0, k1, k2);
  normalize(blend(N, nrm, a, b, c, k0, k1, k2));
  blend(T, tan, a, b, c, k0, k1, k2);
  const u = k0 * ua + k1 * ub + k2 * uc, v = k0 * va + k1 * vb + k2 * vc;
  // TODO: make T perpendicular to N again and unit length (when it
  // has any length left), take the height map's slope at (u, v), and
  // tilt N by it along T and along +v; N stays unit length.

  sample(texture, u, v, albedo);
  phong(out, P, N, albedo, frame.material, frame.lights);
}

// TODO: the height map's slope at (u, v), height units per texel,
// into out (dh/dx, dh/dy): the bilinear patch through the four texels
// around the point (footprint below), differentiated.
function heightSlope(h, t, u, v, out) {
  out[0] = out[1] = 0;
  return out;
}

// ---- Given: the texture sampler of Lab 11 and the Phong model of Lab 10 ----

const around = { i0: 0, i1: 0, j0: 0, j1: 0, fx: 0, fy: 0 };

// The four texels whose centres surround (u, v) (rows j0, j1 already
// times the width) and the weights of i1 and j1.
function footprint(t, u, v) {
  const x = wrap(u, t.wrap) * t.width - 0.5, y = wrap(v, t.wrap) * t.height - 0.5;
  const x0 = Math.floor(x), y0 = Math.floor(y);
  around.i0 = index(x0, t.width, t.wrap);
  around.i1 = index(x0 + 1, t.width, t.wrap);
  around.j0 = index(y0, t.height, t.wrap) * t.width;
  around.j1 = index(y0 + 1, t.height, t.wrap) * t.width;
  around.fx = x - x0;
  around.fy = y - y0;
  return around;
}

function wrap(u, mode) {
  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : u - Math.floor(u);
}

function index(i, n, mode) {
  return mode === 'clamp' ? Math.min(Math.max(i, 0), n - 1) : ((i % n) + n) % n;
}

// The texture's colour at (u, v), r g b in 0..1, by its filter.
function sample(t, u, v, out) {
  out[0] = out[1] = out[2] = 0;
  if (t.filter === 'nearest') {
    const i = index(Math.floor(wrap(u, t.wrap) * t.width), t.width, t.wrap);
    const j = index(Math.floor(wrap(v, t.wrap) * t.height), t.height, t.wrap);
    return add(out, t.texels[j * t.width + i], 1);
  }
  const f = footprint(t, u, v);
  add(out, t.texels[f.j0 + f.i0], (1 - f.fx) * (1 - f.fy));
  add(out, t.texels[f.j0 + f.i1], f.fx * (1 - f.fy));
  add(out, t.texels[f.j1 + f.i0], (1 - f.fx) * f.fy);
  return add(out, t.texels[f.j1 + f.i1], f.fx * f.fy);
}

function add(out, c, weight) {
  const k = weight / 255;
  out[0] += k * (c & 255);
  out[1] += k * ((c >>> 8) & 255);
  out[2] += k * ((c >>> 16) & 255);
  return out;
}

const V = [0, 0, 0], L = [0, 0, 0];

// I = ka albedo + sum over lights (kd max(N.L, 0) albedo + ks max(R.V, 0)^n) colour,
// at view-space point p with unit normal n; at most 1.
function phong(out, p, n, albedo, m, lights) {
  V[0] = -p[0], V[1] = -p[1], V[2] = -p[2];
  if (!directionOf(V)) V[0] = 0, V[1] = 0, V[2] = 1;
  for (let k = 0; k < 3; k++) out[k] = m.ambient * albedo[k];
  for (const light of lights) {
    const l = light.vector;
    if (light.kind === 'directional') L[0] = l[0], L[1] = l[1], L[2] = l[2];
    else if ((L[0] = l[0] - p[0]), (L[1] = l[1] - p[1]), (L[2] = l[2] - p[2]), !directionOf(L)) L[0] = n[0], L[1] = n[1], L[2] = n[2];
    const nl = dot(n, L);
    if (nl <= 0) continue;
    // R = 2 (N.L) N - L: L mirrored about N.
    const rv = Math.max(2 * nl * dot(n, V) - dot(L, V), 0);
    const spec = m.specular * Math.pow(rv, m.shininess);
    for (let k = 0; k < 3; k++) out[k] += (m.diffuse * nl * albedo[k] + spec) * light.color[k];
  }
  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
  return out;
}

// ---- Vectors ----

function blend(out, s, a, b, c, k0, k1, k2) {
  for (let k = 0; k < 3; k++) out[k] = k0 * s[3 * a + k] + k1 * s[3 * b + k] + k2 * s[3 * c + k];
  return out;
}

function dot(x, y) {
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}

function cross(out, x, y) {
  const c0 = x[1] * y[2] - x[2] * y[1], c1 = x[2] * y[0] - x[0] * y[2], c2 = x[0] * y[1] - x[1] * y[0];
  out[0] = c0, out[1] = c1, out[2] = c2;
  return out;
}

function normalize(x) {
  const s = 1 / Math.sqrt(dot(x, x));
  x[0] *= s, x[1] *= s, x[2] *= s;
  return x;
}

// Scales x to unit length; false when it has none.
function directionOf(x) {
  const len2 = dot(x, x);
  if (!(len2 > 0 && Number.isFinite(len2))) return false;
  normalize(x);
  return true;
}
