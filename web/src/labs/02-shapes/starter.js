// Lab 2: Shapes. The cube, the cylinder, the cone and the
// sphere, in object space, with their normals.
//
// Each shape fits in the cube [-1, 1]^3, centred on the origin,
// y up, and is returned as a mesh { positions, normals, indices }:
// three numbers per vertex in positions and normals, three vertex
// numbers per triangle in indices, counter-clockwise seen from
// outside. The mesh builder at the bottom does the bookkeeping.

/**
 * The cube [-1, 1]^3: 6 faces of 4 vertices each, every corner
 * with its face's normal.
 */
export function cube() {
  const mesh = newMesh();
  // TODO: for each face, its 4 corners counter-clockwise seen
  // from outside, then the triangles (first, first + 1,
  // first + 2) and (first, first + 2, first + 3).
  return finish(mesh);
}

/**
 * Sweeps a profile once about the y axis. profile(t), for t from
 * 0 to 1, returns [r, y, nr, ny]: a point at radius r and height
 * y, and the surface's normal there in the same half-plane (to
 * the right of the way the profile travels: the surface faces
 * out).
 *
 * Row j (0 .. rings) is profile(j / rings). Vertex i (0 ..
 * segments) of a row is at the angle a = 2 pi i / segments, at
 * (r cos a, y, -r sin a), with the normal (nr cos a, ny,
 * -nr sin a) made unit. Column `segments` is the seam: column 0
 * again.
 *
 * Where r is 0 (a pole, an apex, a cap's centre) the row is one
 * vertex per quad instead, at the quad's middle angle
 * 2 pi (i + 1/2) / segments, and that quad is one triangle.
 *
 * Quad i of row j has corners a = (i, j), b = (i + 1, j),
 * c = (i + 1, j + 1), d = (i, j + 1): triangles (a, b, c) and
 * (a, c, d).
 */
export function revolve(mesh, segments, rings, profile) {
  // TODO
}

/** A cylinder of radius 1 from y = -1 to 1, with its two caps. */
export function cylinder(segments) {
  const mesh = newMesh();
  // TODO: the side, the cap at y = 1, then the cap at y = -1.
  return finish(mesh);
}

/** A cone: its base of radius 1 at y = -1, its apex at y = 1. */
export function cone(segments) {
  const mesh = newMesh();
  // TODO: the side, then the base.
  return finish(mesh);
}

/**
 * A sphere of radius 1: max(floor(segments / 2), 2) rings, from
 * the south pole to the north.
 */
export function sphere(segments) {
  const mesh = newMesh();
  // TODO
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
