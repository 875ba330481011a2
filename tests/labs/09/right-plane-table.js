// Correct, written otherwise: each plane is a row of coefficients, its
// distance the dot product with (x, y, z, w), the sides' w term scaled by g;
// the outcode bits are worked out once per corner, and the planes are cut in
// the other order, from the top down to the near plane. The polygon left is
// the same, its new corners made on other edges first.
export const differs = 'planes as coefficient rows, cut from the top plane down to the near one';
export const changes = [
  [`function inside(v, plane, g) {
  const x = clip[4 * v], y = clip[4 * v + 1], z = clip[4 * v + 2], w = clip[4 * v + 3];
  switch (plane) {
    case NEAR: return z + w;
    case FAR: return w - z;
    case LEFT: return x + g * w;
    case RIGHT: return g * w - x;
    case BOTTOM: return y + g * w;
    default: return g * w - y;
  }
}`, `// x y z w coefficients of each plane, in the order NEAR FAR LEFT RIGHT BOTTOM TOP.
const PLANES = [[0, 0, 1, 1], [0, 0, -1, 1], [1, 0, 0, 1], [-1, 0, 0, 1], [0, 1, 0, 1], [0, -1, 0, 1]];

function inside(v, plane, g) {
  const [px, py, pz, pw] = PLANES[plane];
  return px * clip[4 * v] + py * clip[4 * v + 1] + pz * clip[4 * v + 2] + (plane <= FAR ? pw : g * pw) * clip[4 * v + 3];
}`],
  [`  for (let plane = NEAR; plane <= TOP && n > 0; plane++) {`, `  for (let plane = TOP; plane >= NEAR && n > 0; plane--) {`],
];
