// The world stage (A3): places each object in the scene with its
// world transform. An object's rotation here turns it about the
// scene's origin; its object-space rotation (the object stage)
// turned it about its own centre.
//
// Written with the frame's accessors (the paper's Figure 6 style):
// getVertex and setVertex read and write one vertex per call. Easy
// to read; the profiler shows what the calls cost next to the
// object stage, which indexes arrays directly.
import { normalize, transformDirection } from './helpers.js';
import { transformPoint } from './helpers.js';

const here = [0, 0, 0];
const there = [0, 0, 0];

export default function world(frame) {
  for (const { firstVertex, vertexCount, worldMatrix } of frame.objects) {
    for (let v = firstVertex; v < firstVertex + vertexCount; v++) {
      frame.getVertex(v, here);
      transformPoint(there, worldMatrix, here[0], here[1], here[2]);
      frame.setVertex(v, there[0], there[1], there[2]);
    }
    // The world transform is rigid (a rotation, then a
    // translation), so normals and tangents turn by the same
    // rotation and never move.
    turn(frame.normals, worldMatrix, firstVertex, vertexCount);
    turn(frame.tangents, worldMatrix, firstVertex, vertexCount);
  }
}

/** Rotates the directions of vertices first .. first + count - 1. */
function turn(d, m, first, count) {
  if (d.length === 0) return; // this frame does not carry the stream
  for (let i = 3 * first; i < 3 * (first + count); i += 3) {
    transformDirection(there, m, d[i], d[i + 1], d[i + 2]);
    normalize(there, there);
    d[i] = there[0];
    d[i + 1] = there[1];
    d[i + 2] = there[2];
  }
}
