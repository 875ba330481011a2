// The edge functions in the textbook form A x + B y + C, worked out in doubles
// but with the coefficients kept per triangle in a Float32Array: C = ax by - ay bx
// keeps 24 bits, which for an edge whose corners lie far from the origin is
// hundreds of units off, so a centre exactly on the edge goes to the wrong one
// of the two triangles that share it.
export const changes = [
  ['const f32 = Math.fround;', `const f32 = Math.fround;
const coefficients = new Float32Array(9); // A, B, C of each edge

// A, B, C of edge a -> b at slot k: E = A x + B y + C.
function setEdge(k, ax, ay, bx, by) {
  coefficients[3 * k] = ay - by;
  coefficients[3 * k + 1] = bx - ax;
  coefficients[3 * k + 2] = ax * by - ay * bx;
}

const edgeAt = (k, px, py) => coefficients[3 * k] * px + coefficients[3 * k + 1] * py + coefficients[3 * k + 2];`],
  ['  const bias0 = bias(bx, by, cx, cy),', '  setEdge(0, bx, by, cx, cy), setEdge(1, cx, cy, ax, ay), setEdge(2, ax, ay, bx, by);\n  const bias0 = bias(bx, by, cx, cy),'],
  ['const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);',
   'const e0 = edgeAt(0, px, py), e1 = edgeAt(1, px, py), e2 = edgeAt(2, px, py);'],
];
