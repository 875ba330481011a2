// Correct, and written otherwise: the cube's 24 corners written out face by
// face, each counter-clockwise seen from outside; the surface of revolution's
// vertices made column by column (every row of one angle, then the next
// angle), with the triangles numbered to match; the caps made before the side.
export const differs = 'the cube as a table of corners, the grid made column by column, caps before the side';
export const changes = [
  [`export function cube() {
  const mesh = newMesh();
  for (const [n, s, t] of FACES) {
    const first = vertexCount(mesh);
    for (const [a, b] of CORNERS) {
      const p = n.map((nk, k) => nk + a * s[k] + b * t[k]);
      addVertex(mesh, p[0], p[1], p[2], n[0], n[1], n[2]);
    }`, `// Each face: its normal, then its corners counter-clockwise from outside.
const CUBE = [
  [[1, 0, 0], [1, -1, 1], [1, -1, -1], [1, 1, -1], [1, 1, 1]],
  [[-1, 0, 0], [-1, -1, -1], [-1, -1, 1], [-1, 1, 1], [-1, 1, -1]],
  [[0, 1, 0], [-1, 1, 1], [1, 1, 1], [1, 1, -1], [-1, 1, -1]],
  [[0, -1, 0], [-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1]],
  [[0, 0, 1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
  [[0, 0, -1], [1, -1, -1], [-1, -1, -1], [-1, 1, -1], [1, 1, -1]],
];

export function cube() {
  const mesh = newMesh();
  for (const [n, ...corners] of CUBE) {
    const first = vertexCount(mesh);
    for (const p of corners) addVertex(mesh, p[0], p[1], p[2], n[0], n[1], n[2]);`],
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
  const at = (i, j, quad) => rows[j].first + (rows[j].pole ? quad : i);`, `export function revolve(mesh, segments, rings, profile) {
  const rows = Array.from({ length: rings + 1 }, (_, j) => profile(j / rings));
  const pole = rows.map(([r]) => Math.abs(r) < 1e-6);
  // Column by column: vertex (i, j) is number[i][j]; a pole has one per quad,
  // made in the column of its quad.
  const number = [];
  for (let i = 0; i <= segments; i++) {
    number.push([]);
    for (let j = 0; j <= rings; j++) {
      if (pole[j] && i === segments) continue;
      const [r, y, nr, ny] = rows[j];
      const a = (2 * Math.PI * (pole[j] ? i + 0.5 : i % segments)) / segments;
      const radius = pole[j] ? 0 : r, n = Math.hypot(nr, ny);
      number[i][j] = addVertex(mesh, radius * Math.cos(a), y, -radius * Math.sin(a),
        (nr * Math.cos(a)) / n, ny / n, (-nr * Math.sin(a)) / n);
    }
  }
  const at = (i, j, quad) => (pole[j] ? number[quad][j] : number[i][j]);`],
  [`  revolve(mesh, segments, 1, (t) => [1, 2 * t - 1, 1, 0]);
  cap(mesh, segments, 1, 1);
  cap(mesh, segments, -1, -1);`, `  cap(mesh, segments, -1, -1);
  cap(mesh, segments, 1, 1);
  revolve(mesh, segments, 1, (t) => [1, 2 * t - 1, 1, 0]);`],
];
