// Correct, and written otherwise: the edge functions in the textbook form
// E = A x + B y + C, the coefficients worked out once per triangle in doubles
// (C = ax by - ay bx is below 2^45 inside the guard band, which a double holds
// exactly), the centre's row part B y + C once per row, and the pixel's index
// counted from the row's start.
export const differs = 'the textbook form A x + B y + C in doubles, its row part once a row';
export const changes = [
  [`  const step0 = -(cy - by) * 256, step1 = -(ay - cy) * 256, step2 = -(by - ay) * 256;
`, `  // Edge a -> b as A x + B y + C: A = ay - by, B = bx - ax, C = ax by - ay bx.
  const A0 = by - cy, B0 = cx - bx, C0 = bx * cy - by * cx;
  const A1 = cy - ay, B1 = ax - cx, C1 = cx * ay - cy * ax;
  const A2 = ay - by, B2 = bx - ax, C2 = ax * by - ay * bx;
`],
  [`    const px = 256 * minX + 128, py = 256 * y + 128;
    let e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
    for (let x = minX, p = y * width + minX; x <= maxX; x++, p++, e0 += step0, e1 += step1, e2 += step2) {`, `    const py = 256 * y + 128, row = y * width;
    const r0 = B0 * py + C0, r1 = B1 * py + C1, r2 = B2 * py + C2;
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128, p = row + x;
      const e0 = A0 * px + r0, e1 = A1 * px + r1, e2 = A2 * px + r2;`],
];
