// Correct, written otherwise: no weights. The corners' positions and
// normals over w are blended with the screen's barycentrics, and so is 1/w;
// the position is their quotient, the normal needs no division at all, as it
// is made unit anyway. The highlight's R . V is 2 (N . L)(N . V) - L . V.
export const differs = 'attributes over w blended, the normal never divided by the blended 1/w; R . V expanded';
export const changes = [
  [`  const q0 = l0 * invW[0], q1 = l1 * invW[1], q2 = l2 * invW[2];
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;
  for (let j = 0; j < 3; j++) {
    point[j] = k0 * P[0][j] + k1 * P[1][j] + k2 * P[2][j];
    normal[j] = k0 * N[0][j] + k1 * N[1][j] + k2 * N[2][j];
  }`, `  const oneOverW = l0 * invW[0] + l1 * invW[1] + l2 * invW[2];
  for (let j = 0; j < 3; j++) {
    point[j] = (l0 * invW[0] * P[0][j] + l1 * invW[1] * P[1][j] + l2 * invW[2] * P[2][j]) / oneOverW;
    normal[j] = l0 * invW[0] * N[0][j] + l1 * invW[1] * N[1][j] + l2 * invW[2] * N[2][j];
  }`],
  [`    for (let k = 0; k < 3; k++) mirror[k] = 2 * nl * n[k] - toLight[k];
    const rv = Math.max(dot(mirror, toEye), 0);`, `    const rv = Math.max(2 * nl * dot(n, toEye) - dot(toLight, toEye), 0);`],
];
