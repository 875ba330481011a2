// The object stage (A1, A2): each object's own scale, rotation and
// translation. It reads the triangle list (listPositions,
// listNormals) and writes the frame's vertex streams, which every
// later stage transforms further.
//
// Direct array access (the paper's Figure 5 style): vertex v's x,
// y, z are at 3v, 3v + 1, 3v + 2 of every stream.
import { normalMatrix, normalize, transform3 } from './helpers.js';
import { transformPoint } from './helpers.js';

const p = [0, 0, 0];
const n = [0, 0, 0];
const N = [0, 0, 0, 0, 0, 0, 0, 0, 0]; // each object's normal matrix, 3x3

export default function object(frame) {
  const { listPositions, listNormals, positions, normals } = frame;
  for (const o of frame.objects) {
    const M = o.objectMatrix;
    // Normals take the inverse transpose: under an uneven scale the
    // matrix itself would tilt them off the surface.
    normalMatrix(N, M);
    const end = o.firstVertex + o.vertexCount;
    for (let v = o.firstVertex; v < end; v++) {
      const i = 3 * v;
      const x = listPositions[i], y = listPositions[i + 1];
      transformPoint(p, M, x, y, listPositions[i + 2]);
      positions[i] = p[0];
      positions[i + 1] = p[1];
      positions[i + 2] = p[2];
      // Flat shading and wireframe carry no normals.
      if (normals.length === 0) continue;
      const nx = listNormals[i], ny = listNormals[i + 1];
      transform3(n, N, nx, ny, listNormals[i + 2]);
      normalize(n, n); // unit length again after the scale
      normals[i] = n[0];
      normals[i + 1] = n[1];
      normals[i + 2] = n[2];
    }
  }
}
