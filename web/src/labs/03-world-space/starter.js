// Lab 3: World space. The world stage puts each object where it
// belongs in the scene.
//
// The object stage (the reference's, unless you switch in your own)
// has already scaled, turned and moved each object by its own
// transform: frame.positions holds its vertices there. Your stage
// moves them on by the object's world transform, in place.
//
// The matrices are the ones you wrote in Lab 1: bring rotationX,
// rotationY, rotationZ, translation and multiply over (paste them
// below, or export them from helpers.js and import them here).
// Matrices are 16 numbers, column-major: (row r, column c) is
// m[4 * c + r].
import { normalize, transformDirection, transformPoint } from './helpers.js';

/**
 * The world transform: turn about the world's x axis, then y, then
 * z (degrees), then move by translate. Each argument is [x, y, z].
 */
export function worldMatrix(rotate, translate) {
  // TODO
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

const q = [0, 0, 0];

export default function world(frame) {
  for (const o of frame.objects) {
    const W = worldMatrix(o.worldRotate, o.worldTranslate);
    const first = 3 * o.firstVertex, end = 3 * (o.firstVertex + o.vertexCount);
    // TODO: move each of the object's vertices, p = W p, in place.
    // TODO: turn its normals (when frame.normals.length > 0) and its
    // tangents (when frame.tangents.length > 0). They are directions:
    // they turn, but never move.
  }
}
