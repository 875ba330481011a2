// Correct, written otherwise: the face normals worked out inline from the
// index buffer into a scratch array of doubles, each sum divided by its
// Math.hypot length; the highlight from R . V = 2 (N . L)(N . V) - L . V,
// with no R built, and the point light's L divided by its own length.
export const differs = 'face normals summed inline in doubles and divided by their hypot; R . V expanded without building R';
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
}`, `let sums = new Float64Array(0);

function vertexNormals(frame) {
  const p = frame.positions, idx = frame.indices, n = frame.normals;
  if (sums.length < n.length) sums = new Float64Array(n.length);
  sums.fill(0);
  for (let i = 0; i < 3 * frame.triangleCount; i += 3) {
    const A = 3 * idx[i], B = 3 * idx[i + 1], C = 3 * idx[i + 2];
    const ux = p[B] - p[A], uy = p[B + 1] - p[A + 1], uz = p[B + 2] - p[A + 2];
    const wx = p[C] - p[A], wy = p[C + 1] - p[A + 1], wz = p[C + 2] - p[A + 2];
    const nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    for (const v of [A, B, C]) {
      sums[v] += nx;
      sums[v + 1] += ny;
      sums[v + 2] += nz;
    }
  }
  for (let v = 0; v < n.length; v += 3) {
    const length = Math.hypot(sums[v], sums[v + 1], sums[v + 2]);
    const s = length > 0 ? 1 / length : 0; // a vertex no face uses keeps 0
    n[v] = sums[v] * s;
    n[v + 1] = sums[v + 1] * s;
    n[v + 2] = sums[v + 2] * s;
  }
}`],
  [`    const L = light.vector;
    if (light.kind === 'directional') {
      toLight[0] = L[0];
      toLight[1] = L[1];
      toLight[2] = L[2];
    } else {
      normalize(toLight, subtract(toLight, L, p));
    }
    const nl = dot(n, toLight);
    if (nl <= 0) continue;
    for (let k = 0; k < 3; k++) mirror[k] = 2 * nl * n[k] - toLight[k];
    const rv = Math.max(dot(mirror, toEye), 0);`, `    const L = light.vector, point = light.kind === 'point';
    for (let k = 0; k < 3; k++) toLight[k] = point ? L[k] - p[k] : L[k];
    const length = point ? Math.hypot(toLight[0], toLight[1], toLight[2]) : 1;
    for (let k = 0; k < 3; k++) toLight[k] /= length;
    const nl = dot(n, toLight);
    if (!(nl > 0)) continue;
    const rv = Math.max(2 * nl * dot(n, toEye) - dot(toLight, toEye), 0);`],
];
