// Correct, and written otherwise: objectMatrix as the closed form of
// T Rz Ry Rx S, its nine rotation entries multiplied out by hand and each column
// scaled by its axis's factor, with no product of matrices at all; the vertices
// moved by a loop over the stream's numbers, three at a time.
export const differs = 'the object matrix in closed form (Rz Ry Rx multiplied out, columns scaled), vertices walked by stream index';
export const changes = [
  [`  const S = scaling(scale[0], scale[1], scale[2]);
  const R = multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])));
  const T = translation(translate[0], translate[1], translate[2]);
  return multiply(T, multiply(R, S));`, `  const [cx, cy, cz] = rotate.map((d) => Math.cos(radians(d)));
  const [sx, sy, sz] = rotate.map((d) => Math.sin(radians(d)));
  // Rz Ry Rx, row by row.
  const R = [
    [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
    [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
    [-sy, cy * sx, cy * cx],
  ];
  const m = new Array(16).fill(0);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[4 * c + r] = R[r][c] * scale[c];
  m[12] = translate[0];
  m[13] = translate[1];
  m[14] = translate[2];
  m[15] = 1;
  return m;`],
  [`  for (let v = first; v < first + count; v++) {
    const x = from[3 * v], y = from[3 * v + 1], z = from[3 * v + 2];
    out[3 * v] = M[0] * x + M[4] * y + M[8] * z + M[12];
    out[3 * v + 1] = M[1] * x + M[5] * y + M[9] * z + M[13];
    out[3 * v + 2] = M[2] * x + M[6] * y + M[10] * z + M[14];
  }`, `  for (let i = 3 * first; i < 3 * (first + count); i += 3) {
    for (let r = 0; r < 3; r++) {
      out[i + r] = M[12 + r] + M[r] * from[i] + M[4 + r] * from[i + 1] + M[8 + r] * from[i + 2];
    }
  }`],
];
