// Lab 1: Transformations. The object stage, from the matrices up.
//
// A matrix is 16 numbers in column-major order, as the frame keeps
// its own: element (row r, column c) is m[4 * c + r], so the
// translation sits in m[12], m[13], m[14]. Angles are in degrees.
// Each function below returns a new matrix; replace the TODOs.
import { normalMatrix, normalize, transform3 } from './helpers.js';

/** The identity: leaves every point where it is. */
export function identity() {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/** Scales x, y and z by sx, sy and sz. */
export function scaling(sx, sy, sz) {
  return identity(); // TODO
}

/** Turns by `degrees` about the x axis: y towards z. */
export function rotationX(degrees) {
  return identity(); // TODO
}

/** Turns by `degrees` about the y axis: z towards x. */
export function rotationY(degrees) {
  return identity(); // TODO
}

/** Turns by `degrees` about the z axis: x towards y. */
export function rotationZ(degrees) {
  return identity(); // TODO
}

/** Moves every point by (tx, ty, tz). */
export function translation(tx, ty, tz) {
  return identity(); // TODO
}

/** The product a b: apply b first, then a. */
export function multiply(a, b) {
  return identity(); // TODO
}

/**
 * An object's own transform: scale, then rotate about x, then y,
 * then z, then translate. Each argument is [x, y, z].
 */
export function objectMatrix(scale, rotate, translate) {
  return identity(); // TODO
}

/**
 * Writes M (x, y, z, 1) into `out` for vertices first .. first +
 * count - 1 of `from`: vertex v is at 3v, 3v + 1, 3v + 2.
 */
export function transformVertices(M, from, out, first, count) {
  // TODO: for now every vertex stays where the list has it.
  for (let i = 3 * first; i < 3 * (first + count); i++) out[i] = from[i];
}

// ---- given: the stage itself --------------------------------------

const N = new Float32Array(9); // each object's normal matrix, 3x3
const n = [0, 0, 0];

export default function object(frame) {
  for (const o of frame.objects) {
    const M = objectMatrix(o.scale, o.rotate, o.translate);
    transformVertices(M, frame.listPositions, frame.positions, o.firstVertex, o.vertexCount);
    if (frame.normals.length > 0) transformNormals(M, frame, o);
  }
}

// Normals (shaded modes only; wireframe has none) take the inverse
// transpose of M, so they stay at right angles to the surface.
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
