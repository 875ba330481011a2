// Lab 2, solved as a student would: the cube face by face from
// its normal and two axes in the face, and every curved shape as
// a profile swept about y by one revolve().

// Each face: its outward normal n and two axes s, t in the face
// with s x t = n, so that n - s - t, n + s - t, n + s + t and
// n - s + t run counter-clockwise seen from outside.
const FACES = [
  [[1, 0, 0], [0, 0, -1], [0, 1, 0]], // +x
  [[-1, 0, 0], [0, 0, 1], [0, 1, 0]], // -x
  [[0, 1, 0], [1, 0, 0], [0, 0, -1]], // +y
  [[0, -1, 0], [1, 0, 0], [0, 0, 1]], // -y
  [[0, 0, 1], [1, 0, 0], [0, 1, 0]], // +z
  [[0, 0, -1], [-1, 0, 0], [0, 1, 0]], // -z
];
const CORNERS = [[-1, -1], [1, -1], [1, 1], [-1, 1]];

export function cube() {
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
}

export function revolve(mesh, segments, rings, profile) {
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
}

// A flat disc of radius 1 at height y, facing up (+1) or down
// (-1): swept from the rim in facing up, from the centre out down.
function cap(mesh, segments, y, facing) {
  const r = (t) => (facing > 0 ? 1 - t : t);
  revolve(mesh, segments, 1, (t) => [r(t), y, 0, facing]);
}

export function cylinder(segments) {
  const mesh = newMesh();
  revolve(mesh, segments, 1, (t) => [1, 2 * t - 1, 1, 0]);
  cap(mesh, segments, 1, 1);
  cap(mesh, segments, -1, -1);
  return finish(mesh);
}

export function cone(segments) {
  const mesh = newMesh();
  // The slant rises 2 for every 1 it comes in: the normal is
  // (2, 1), made unit.
  revolve(mesh, segments, 1, (t) => [1 - t, 2 * t - 1, 2, 1]);
  cap(mesh, segments, -1, -1);
  return finish(mesh);
}

export function sphere(segments) {
  const mesh = newMesh();
  const rings = Math.max(Math.floor(segments / 2), 2);
  revolve(mesh, segments, rings, (t) => {
    const latitude = Math.PI * (t - 0.5);
    const r = Math.cos(latitude), y = Math.sin(latitude);
    return [r, y, r, y];
  });
  return finish(mesh);
}

// ---- given: the mesh builder ----------------------------------

/** An empty mesh to add to. */
export function newMesh() {
  return { positions: [], normals: [], indices: [] };
}

/** Adds a vertex: position x y z, normal nx ny nz; its number. */
export function addVertex(mesh, x, y, z, nx, ny, nz) {
  mesh.positions.push(x, y, z);
  mesh.normals.push(nx, ny, nz);
  return mesh.positions.length / 3 - 1;
}

/** Adds the triangle a, b, c: counter-clockwise from outside. */
export function addTriangle(mesh, a, b, c) {
  mesh.indices.push(a, b, c);
}

/** The number the next vertex will get. */
export function vertexCount(mesh) {
  return mesh.positions.length / 3;
}

/** The finished mesh, in the typed arrays the pipeline keeps. */
export function finish(mesh) {
  return {
    positions: new Float32Array(mesh.positions),
    normals: new Float32Array(mesh.normals),
    indices: new Uint32Array(mesh.indices),
  };
}

// ---- given: the object stage ----------------------------------

// This lab's work is the shapes above: the object stage hands
// every vertex on where the triangle list has it.
export default function object(frame) {
  frame.positions.set(frame.listPositions);
  frame.normals.set(frame.listNormals);
}
