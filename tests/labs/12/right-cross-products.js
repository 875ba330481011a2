// Correct, written otherwise: the tangent made perpendicular by two cross
// products, (N x T) x N, which for a unit N is T - (N . T) N; the handedness
// from the sign of the determinant and the sign of the dot product taken
// apart; the slope along x as the bottom row's difference plus the patch's
// twist times fy.
export const differs = 'Gram-Schmidt by (N x T) x N, handedness as a product of signs, the slope expanded around h00';
export const changes = [
  [`  for (let k = 0; k < 3; k++) dPdv[k] = (e2[k] * du1 - e1[k] * du2) * det;
  blend(N, nrm, a, b, c, 1, 0, 0);
  blend(T, tan, a, b, c, 1, 0, 0);
  handedness = dot(cross(B, N, T), dPdv) < 0 ? -1 : 1;`, `  for (let k = 0; k < 3; k++) dPdv[k] = e2[k] * du1 - e1[k] * du2;
  blend(N, nrm, a, b, c, 1, 0, 0);
  blend(T, tan, a, b, c, 1, 0, 0);
  const side = dot(cross(B, N, T), dPdv);
  handedness = det !== 0 && side !== 0 && (det < 0) !== (side < 0) ? -1 : 1;`],
  [`  const nt = dot(N, T);
  for (let k = 0; k < 3; k++) T[k] -= nt * N[k];
  if (dot(T, T) > 0) {
    normalize(T);`, `  cross(T, cross(B, N, T), N);
  if (dot(T, T) > 0) {
    normalize(T);`],
  [`  out[0] = (h10 - h00) * (1 - f.fy) + (h11 - h01) * f.fy;
  out[1] = (h01 - h00) * (1 - f.fx) + (h11 - h10) * f.fx;`, `  const twist = h11 - h01 - h10 + h00;
  out[0] = h10 - h00 + f.fy * twist;
  out[1] = h01 - h00 + f.fx * twist;`],
];
