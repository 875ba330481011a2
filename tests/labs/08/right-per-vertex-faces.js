// Correct, written otherwise: the other loop order. Each vertex first learns
// which faces it belongs to (a count, then offsets, then the faces: a
// vertex-to-face table), and then sums its own faces' cross products and
// divides by the length once. The highlight's R is built as L mirrored by
// subtracting it from twice its projection on N, channel by channel.
export const differs = 'a vertex-to-face table and one sum per vertex, instead of every face adding to its corners';
export const changes = [
  [`function vertexNormals(frame) {
  const n = frame.normals, idx = frame.indices;
  n.fill(0);
  for (let t = 0; t < frame.triangleCount; t++) {
    corners(frame, t);
    for (let k = 0; k < 3; k++) {
      const v = 3 * idx[3 * t + k];
      n[v] += face[0];
      n[v + 1] += face[1];
      n[v + 2] += face[2];
    }
  }
  for (let v = 0; v < n.length; v += 3) {
    q[0] = n[v];
    q[1] = n[v + 1];
    q[2] = n[v + 2];
    normalize(q, q);
    n[v] = q[0];
    n[v + 1] = q[1];
    n[v + 2] = q[2];
  }
}`, `let start = new Uint32Array(0), faces = new Uint32Array(0), faceNormals = new Float64Array(0);

function vertexNormals(frame) {
  const V = frame.vertexCount, T = frame.triangleCount, idx = frame.indices, n = frame.normals;
  if (start.length < V + 1) start = new Uint32Array(V + 1);
  if (faces.length < 3 * T) faces = new Uint32Array(3 * T);
  if (faceNormals.length < 3 * T) faceNormals = new Float64Array(3 * T);
  start.fill(0);
  for (let i = 0; i < 3 * T; i++) start[idx[i] + 1]++;
  for (let v = 0; v < V; v++) start[v + 1] += start[v];
  const next = start.slice(0, V);
  for (let t = 0; t < T; t++) {
    corners(frame, t);
    faceNormals.set(face, 3 * t);
    for (let k = 0; k < 3; k++) faces[next[idx[3 * t + k]]++] = t;
  }
  for (let v = 0; v < V; v++) {
    let x = 0, y = 0, z = 0;
    for (let f = start[v]; f < start[v + 1]; f++) {
      x += faceNormals[3 * faces[f]];
      y += faceNormals[3 * faces[f] + 1];
      z += faceNormals[3 * faces[f] + 2];
    }
    const length = Math.sqrt(x * x + y * y + z * z);
    const s = length > 0 ? 1 / length : 0; // a vertex no face uses keeps 0
    n[3 * v] = x * s;
    n[3 * v + 1] = y * s;
    n[3 * v + 2] = z * s;
  }
}`],
  [`    for (let k = 0; k < 3; k++) mirror[k] = 2 * nl * n[k] - toLight[k];`, `    for (let k = 0; k < 3; k++) mirror[k] = nl * n[k];
    for (let k = 0; k < 3; k++) mirror[k] += mirror[k] - toLight[k];`],
];
