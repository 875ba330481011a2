// Correct, and written otherwise: the cube's faces from the three axes and two
// signs, s and t the next two axes in cyclic order (swapped on the negative
// side, so that s x t is still the outward normal); the surface of revolution
// stitched row by row as it is made, each row against the one before; the
// sphere's profile as sin and -cos of pi t.
export const differs = 'cube faces from cyclic axes, rows stitched as they are made, the sphere as (sin pi t, -cos pi t)';
export const changes = [
  [`export function cube() {
  const mesh = newMesh();
  for (const [n, s, t] of FACES) {`, `export function cube() {
  const mesh = newMesh();
  const unit = (k) => [0, 1, 2].map((j) => (j === k ? 1 : 0));
  const faces = [];
  for (let k = 0; k < 3; k++) {
    const next = unit((k + 1) % 3), after = unit((k + 2) % 3);
    faces.push([unit(k), next, after]);
    faces.push([unit(k).map((x) => -x), after, next]);
  }
  for (const [n, s, t] of faces) {`],
  [`export function revolve(mesh, segments, rings, profile) {
  const rows = [];
  for (let j = 0; j <= rings; j++) {
    const [r, y, nr, ny] = profile(j / rings);
    const pole = Math.abs(r) < 1e-6;
    rows.push({ first: vertexCount(mesh), pole });
    const shift = pole ? 0.5 : 0;
    const columns = pole ? segments : segments + 1;
    for (let i = 0; i < columns; i++) {
      // i % segments: the seam's column is column 0, to the bit.
      const a = (2 * Math.PI * ((i % segments) + shift)) / segments;
      const c = Math.cos(a), s = -Math.sin(a);
      const k = 1 / Math.hypot(nr, ny);
      const radius = pole ? 0 : r;
      addVertex(mesh, radius * c, y, radius * s,
        k * nr * c, k * ny, k * nr * s);
    }
  }
  // On a pole's row, quad i has the one vertex i.
  const at = (i, j, quad) => rows[j].first + (rows[j].pole ? quad : i);
  for (let j = 0; j < rings; j++) {
    for (let i = 0; i < segments; i++) {
      const a = at(i, j, i), b = at(i + 1, j, i);
      const c = at(i + 1, j + 1, i), d = at(i, j + 1, i);
      if (a !== b) addTriangle(mesh, a, b, c);
      if (c !== d) addTriangle(mesh, a, c, d);
    }
  }
}`, `export function revolve(mesh, segments, rings, profile) {
  let below = null;
  for (let j = 0; j <= rings; j++) {
    const row = addRow(mesh, segments, profile(j / rings));
    if (below) stitch(mesh, segments, below, row);
    below = row;
  }
}

// One row of the grid: its first vertex, and whether it is a pole.
function addRow(mesh, segments, [r, y, nr, ny]) {
  const row = { first: vertexCount(mesh), pole: Math.abs(r) < 1e-6 };
  const length = Math.sqrt(nr * nr + ny * ny);
  const count = row.pole ? segments : segments + 1;
  for (let i = 0; i < count; i++) {
    // A pole's vertex sits mid-quad; a column's angle comes from i mod N.
    const a = (2 * Math.PI * (row.pole ? i + 0.5 : i % segments)) / segments;
    const x = Math.cos(a), z = -Math.sin(a);
    const radius = row.pole ? 0 : r;
    addVertex(mesh, radius * x, y, radius * z, (nr * x) / length, ny / length, (nr * z) / length);
  }
  return row;
}

// Quad i between two rows: a b c and a c d, one triangle where a row is a pole.
function stitch(mesh, segments, lower, upper) {
  const corner = (row, i, quad) => row.first + (row.pole ? quad : i);
  for (let i = 0; i < segments; i++) {
    const a = corner(lower, i, i), b = corner(lower, i + 1, i);
    const c = corner(upper, i + 1, i), d = corner(upper, i, i);
    if (!lower.pole) addTriangle(mesh, a, b, c);
    if (!upper.pole) addTriangle(mesh, a, c, d);
  }
}`],
  [`    const latitude = Math.PI * (t - 0.5);
    const r = Math.cos(latitude), y = Math.sin(latitude);
    return [r, y, r, y];`, `    // cos(pi (t - 1/2)) = sin(pi t), sin(pi (t - 1/2)) = -cos(pi t).
    const r = Math.sin(Math.PI * t), y = -Math.cos(Math.PI * t);
    return [r, y, r, y];`],
];
