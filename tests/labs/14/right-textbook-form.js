// Correct, and written otherwise: the edge functions in the textbook form
// E = A x + B y + C with the coefficients worked out once per triangle in
// doubles. C = ax by - ay bx is below 2^45 inside the guard band and A x + B y
// below 2^46: a double holds every one of them exactly, so nothing rounds.
export const differs = 'the textbook form A x + B y + C, coefficients once per triangle, in doubles';
export const changes = [
  ['  const bias0 = bias(bx, by, cx, cy),', `  // Edge p -> q as A x + B y + C: A = py - qy, B = qx - px, C = px qy - py qx.
  const A0 = by - cy, B0 = cx - bx, C0 = bx * cy - by * cx;
  const A1 = cy - ay, B1 = ax - cx, C1 = cx * ay - cy * ax;
  const A2 = ay - by, B2 = bx - ax, C2 = ax * by - ay * bx;
  const bias0 = bias(bx, by, cx, cy),`],
  ['const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);',
   'const e0 = A0 * px + B0 * py + C0, e1 = A1 * px + B1 * py + C1, e2 = A2 * px + B2 * py + C2;'],
];
