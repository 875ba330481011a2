// Lab 1, solved as a student would: each matrix written out, the
// composition as products, the vertices moved in a plain loop.
import { normalMatrix, normalize, transform3 } from './helpers.js';

export function identity() {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

export function scaling(sx, sy, sz) {
  const m = identity();
  m[0] = sx;
  m[5] = sy;
  m[10] = sz;
  return m;
}

const radians = (degrees) => (degrees * Math.PI) / 180;

export function rotationX(degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const m = identity();
  m[5] = c; m[9] = -s;
  m[6] = s; m[10] = c;
  return m;
}

export function rotationY(degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const m = identity();
  m[0] = c; m[8] = s;
  m[2] = -s; m[10] = c;
  return m;
}

export function rotationZ(degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const m = identity();
  m[0] = c; m[4] = -s;
  m[1] = s; m[5] = c;
  return m;
}

export function translation(tx, ty, tz) {
  const m = identity();
  m[12] = tx;
  m[13] = ty;
  m[14] = tz;
  return m;
}

export function multiply(a, b) {
  const m = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) m[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return m;
}

export function objectMatrix(scale, rotate, translate) {
  const S = scaling(scale[0], scale[1], scale[2]);
  const R = multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])));
  const T = translation(translate[0], translate[1], translate[2]);
  return multiply(T, multiply(R, S));
}

export function transformVertices(M, from, out, first, count) {
  for (let v = first; v < first + count; v++) {
    const x = from[3 * v], y = from[3 * v + 1], z = from[3 * v + 2];
    out[3 * v] = M[0] * x + M[4] * y + M[8] * z + M[12];
    out[3 * v + 1] = M[1] * x + M[5] * y + M[9] * z + M[13];
    out[3 * v + 2] = M[2] * x + M[6] * y + M[10] * z + M[14];
  }
}

const N = new Float32Array(9);
const n = [0, 0, 0];

export default function object(frame) {
  for (const o of frame.objects) {
    const M = objectMatrix(o.scale, o.rotate, o.translate);
    transformVertices(M, frame.listPositions, frame.positions, o.firstVertex, o.vertexCount);
    if (frame.normals.length > 0) transformNormals(M, frame, o);
  }
}

function transformNormals(M, frame, o) {
  normalMatrix(N, M);
  const from = frame.listNormals, out = frame.normals;
  for (let i = 3 * o.firstVertex; i < 3 * (o.firstVertex + o.vertexCount); i += 3) {
    normalize(n, transform3(n, N, from[i], from[i + 1], from[i + 2]));
    out[i] = n[0];
    out[i + 1] = n[1];
    out[i + 2] = n[2];
  }
}
