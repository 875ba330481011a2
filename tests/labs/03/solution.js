// Lab 3, solved as a student would: the Lab 1 matrices brought over,
// the world matrix composed from them, vertices moved in place and
// normals and tangents turned.
import { normalize, transformDirection, transformPoint } from './helpers.js';

function identity() {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

const radians = (degrees) => (degrees * Math.PI) / 180;

function rotationX(degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const m = identity();
  m[5] = c; m[9] = -s;
  m[6] = s; m[10] = c;
  return m;
}

function rotationY(degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const m = identity();
  m[0] = c; m[8] = s;
  m[2] = -s; m[10] = c;
  return m;
}

function rotationZ(degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const m = identity();
  m[0] = c; m[4] = -s;
  m[1] = s; m[5] = c;
  return m;
}

function translation(tx, ty, tz) {
  const m = identity();
  m[12] = tx;
  m[13] = ty;
  m[14] = tz;
  return m;
}

function multiply(a, b) {
  const m = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) m[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return m;
}

export function worldMatrix(rotate, translate) {
  const R = multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])));
  return multiply(translation(translate[0], translate[1], translate[2]), R);
}

const q = [0, 0, 0];

export default function world(frame) {
  for (const o of frame.objects) {
    const W = worldMatrix(o.worldRotate, o.worldTranslate);
    const first = 3 * o.firstVertex, end = 3 * (o.firstVertex + o.vertexCount);
    const p = frame.positions;
    for (let i = first; i < end; i += 3) {
      transformPoint(q, W, p[i], p[i + 1], p[i + 2]);
      p[i] = q[0];
      p[i + 1] = q[1];
      p[i + 2] = q[2];
    }
    turn(frame.normals, W, first, end);
    turn(frame.tangents, W, first, end);
  }
}

function turn(d, W, first, end) {
  if (d.length === 0) return;
  for (let i = first; i < end; i += 3) {
    normalize(q, transformDirection(q, W, d[i], d[i + 1], d[i + 2]));
    d[i] = q[0];
    d[i + 1] = q[1];
    d[i + 2] = q[2];
  }
}
