// helpers.js: small vector and matrix helpers the stages share. A
// stage imports what it needs:   import { dot, normalize } from
// './helpers.js';
//
// Vectors are plain arrays [x, y, z]. Each function writes its
// answer into `out` (the first argument) and returns it, so a stage
// can make its vectors once, at the top of the module, and reuse
// them every frame instead of making new ones per vertex. Matrices
// are the frame's: 16 floats, column-major, so element (row r,
// column c) is m[4 * c + r].

/** out = M (x, y, z, 1): a point, moved by the matrix's translation too. */
export function transformPoint(out, m, x, y, z) {
  out[0] = m[0] * x + m[4] * y + m[8] * z + m[12];
  out[1] = m[1] * x + m[5] * y + m[9] * z + m[13];
  out[2] = m[2] * x + m[6] * y + m[10] * z + m[14];
  return out;
}

/** out = M (x, y, z, 1) with all four of x y z w: for clip space. */
export function transformPoint4(out, m, x, y, z) {
  out[0] = m[0] * x + m[4] * y + m[8] * z + m[12];
  out[1] = m[1] * x + m[5] * y + m[9] * z + m[13];
  out[2] = m[2] * x + m[6] * y + m[10] * z + m[14];
  out[3] = m[3] * x + m[7] * y + m[11] * z + m[15];
  return out;
}

/** out = the 3x3 part of M times (x, y, z): a direction, never moved. */
export function transformDirection(out, m, x, y, z) {
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/**
 * out = the matrix normals go through, for M's 3x3 part: 9 floats,
 * column-major (element (r, c) at out[3c + r]). It keeps normals at right
 * angles to the surface even when the object is scaled unevenly. It is the
 * inverse transpose up to a positive scale, which normalizing takes away.
 */
export function normalMatrix(out, m) {
  const a = m[0], b = m[4], c = m[8]; // row 0
  const d = m[1], e = m[5], f = m[9]; // row 1
  const g = m[2], h = m[6], i = m[10]; // row 2
  // The inverse is the transposed cofactor matrix over the determinant,
  // so the inverse transpose is the cofactor matrix over it. Only the
  // determinant's sign is kept (a mirror turns normals inside out): the
  // cofactors need no division, so a scale of 0 that flattens the object
  // still leaves its normals defined, as in the reference stage.
  const A = e * i - f * h, B = f * g - d * i, C = d * h - e * g;
  const det = a * A + b * B + c * C;
  const s = det < 0 ? -1 : 1;
  // row 0
  out[0] = A * s;
  out[3] = B * s;
  out[6] = C * s;
  // row 1
  out[1] = (c * h - b * i) * s;
  out[4] = (a * i - c * g) * s;
  out[7] = (b * g - a * h) * s;
  // row 2
  out[2] = (b * f - c * e) * s;
  out[5] = (c * d - a * f) * s;
  out[8] = (a * e - b * d) * s;
  return out;
}

/** out = N (x, y, z) for a 3x3 column-major matrix N. */
export function transform3(out, n, x, y, z) {
  out[0] = n[0] * x + n[3] * y + n[6] * z;
  out[1] = n[1] * x + n[4] * y + n[7] * z;
  out[2] = n[2] * x + n[5] * y + n[8] * z;
  return out;
}

export function dot(a, b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** out = a x b: at right angles to both, as long as their parallelogram. */
export function cross(out, a, b) {
  const x = a[1] * b[2] - a[2] * b[1];
  const y = a[2] * b[0] - a[0] * b[2];
  const z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

export function subtract(out, a, b) {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

/** out = a / |a|; the zero vector stays zero. */
export function normalize(out, a) {
  const length = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const s = length > 0 ? 1 / length : 0;
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}

const toEye = [0, 0, 0], toLight = [0, 0, 0], mirrored = [0, 0, 0];

/**
 * The Phong lighting model at view-space point p with unit normal n (the eye
 * is at the origin), for a surface of colour `albedo`:
 *   I = ka albedo + sum over the lights of
 *         (kd max(N.L, 0) albedo + ks max(R.V, 0)^n) light colour
 * Writes r g b, each at most 1, into out.
 */
export function phong(out, p, n, albedo, material, lights) {
  const { ambient, diffuse, specular, shininess } = material;
  toEye[0] = -p[0];
  toEye[1] = -p[1];
  toEye[2] = -p[2];
  normalize(toEye, toEye);
  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k];
  for (const light of lights) {
    const L = light.vector;
    if (light.kind === 'directional') {
      toLight[0] = L[0];
      toLight[1] = L[1];
      toLight[2] = L[2];
    } else {
      normalize(toLight, subtract(toLight, L, p));
    }
    const nl = dot(n, toLight);
    if (nl <= 0) continue; // the light is behind the surface
    // R: the light's direction mirrored about the normal, 2 (N.L) N
    // - L.
    for (let k = 0; k < 3; k++) mirrored[k] = 2 * nl * n[k] - toLight[k];
    const rv = Math.max(dot(mirrored, toEye), 0);
    const highlight = specular * Math.pow(rv, shininess);
    for (let k = 0; k < 3; k++) {
      out[k] += (diffuse * nl * albedo[k] + highlight) * light.color[k];
    }
  }
  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
  return out;
}
