// Lab 12: Bump mapping. Per-pixel Phong with the normal tilted by the
// slope of a height map, along the surface's +u and +v directions.
// Coverage and the depth test are given (./coverage.js).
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

  // Which way +v runs: b = handedness * cross(n, t). On the triangle the
  // position is affine in (u, v), and dP/dv = (e2 du1 - e1 du2) / det;
  // only its side of cross(n, t) matters, so det enters by its sign.
  for (let k = 0; k < 3; k++) {
    e1[k] = pos[3 * b + k] - pos[3 * a + k];
    e2[k] = pos[3 * c + k] - pos[3 * a + k];
  }
  const du1 = ub - ua, dv1 = vb - va, du2 = uc - ua, dv2 = vc - va;
  const det = du1 * dv2 - du2 * dv1;
  for (let k = 0; k < 3; k++) dPdv[k] = (e2[k] * du1 - e1[k] * du2) * det;
  blend(N, nrm, a, b, c, 1, 0, 0);
  blend(T, tan, a, b, c, 1, 0, 0);
  handedness = dot(cross(B, N, T), dPdv) < 0 ? -1 : 1;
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
  // Gram-Schmidt: interpolation bent the tangent off the surface.
  const nt = dot(N, T);
  for (let k = 0; k < 3; k++) T[k] -= nt * N[k];
  if (dot(T, T) > 0) {
    normalize(T);
    heightSlope(frame.heightMap, texture, u, v, slope);
    cross(B, N, T);
    for (let k = 0; k < 3; k++) N[k] -= BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);
    normalize(N);
  }
  sample(texture, u, v, albedo);
  phong(out, P, N, albedo, frame.material, frame.lights);
}

// The height map's slope at (u, v), height units per texel, into out:
// the bilinear patch through the four texels around the point,
// differentiated in x and in y.
function heightSlope(h, t, u, v, out) {
  const f = footprint(t, u, v);
  const h00 = h[f.j0 + f.i0], h10 = h[f.j0 + f.i1], h01 = h[f.j1 + f.i0], h11 = h[f.j1 + f.i1];
  out[0] = (h10 - h00) * (1 - f.fy) + (h11 - h01) * f.fy;
  out[1] = (h01 - h00) * (1 - f.fx) + (h11 - h10) * f.fx;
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
