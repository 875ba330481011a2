// The cube made of its 8 corners, each shared by the three faces that meet there
// with one normal pointing out of the corner: the folds are shaded as if rounded.
export const changes = [[`export function cube() {
  const mesh = newMesh();
  for (const [n, s, t] of FACES) {
    const first = vertexCount(mesh);
    for (const [a, b] of CORNERS) {
      const p = n.map((nk, k) => nk + a * s[k] + b * t[k]);
      addVertex(mesh, p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    addTriangle(mesh, first, first + 1, first + 2);
    addTriangle(mesh, first, first + 2, first + 3);
  }
  return finish(mesh);
}`, `export function cube() {
  const mesh = newMesh();
  const corner = new Map();
  const vertex = (p) => {
    const key = p.join();
    if (!corner.has(key)) corner.set(key, addVertex(mesh, p[0], p[1], p[2], p[0] / Math.sqrt(3), p[1] / Math.sqrt(3), p[2] / Math.sqrt(3)));
    return corner.get(key);
  };
  for (const [n, s, t] of FACES) {
    const v = CORNERS.map(([a, b]) => vertex(n.map((nk, k) => nk + a * s[k] + b * t[k])));
    addTriangle(mesh, v[0], v[1], v[2]);
    addTriangle(mesh, v[0], v[2], v[3]);
  }
  return finish(mesh);
}`]];
