// Correct, and written otherwise: the world matrix in closed form, Rz Ry Rx
// multiplied out by hand with the translation as its last column; points moved
// and directions turned by the matrix's entries written out, with no helpers.
export const differs = 'the world matrix in closed form, points and directions moved by its entries written out';
export const changes = [
  [`export function worldMatrix(rotate, translate) {
  const R = multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])));
  return multiply(translation(translate[0], translate[1], translate[2]), R);
}`, `export function worldMatrix(rotate, translate) {
  const [cx, cy, cz] = rotate.map((d) => Math.cos(radians(d)));
  const [sx, sy, sz] = rotate.map((d) => Math.sin(radians(d)));
  // Column by column: Rz Ry Rx applied to x, y and z, then the translation.
  return [
    cz * cy, sz * cy, -sy, 0,
    cz * sy * sx - sz * cx, sz * sy * sx + cz * cx, cy * sx, 0,
    cz * sy * cx + sz * sx, sz * sy * cx - cz * sx, cy * cx, 0,
    translate[0], translate[1], translate[2], 1,
  ];
}`],
  [`    const p = frame.positions;
    for (let i = first; i < end; i += 3) {
      transformPoint(q, W, p[i], p[i + 1], p[i + 2]);
      p[i] = q[0];
      p[i + 1] = q[1];
      p[i + 2] = q[2];
    }
    turn(frame.normals, W, first, end);
    turn(frame.tangents, W, first, end);`, `    const p = frame.positions;
    for (let i = first; i < end; i += 3) {
      const x = p[i], y = p[i + 1], z = p[i + 2];
      for (let r = 0; r < 3; r++) p[i + r] = W[r] * x + W[4 + r] * y + W[8 + r] * z + W[12 + r];
    }
    for (const d of [frame.normals, frame.tangents]) {
      for (let i = first; i < end && d.length > 0; i += 3) {
        const x = d[i], y = d[i + 1], z = d[i + 2];
        const n = [0, 1, 2].map((r) => W[r] * x + W[4 + r] * y + W[8 + r] * z);
        const length = Math.hypot(n[0], n[1], n[2]);
        for (let r = 0; r < 3; r++) d[i + r] = n[r] / length;
      }
    }`],
];
