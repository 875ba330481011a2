// Correct, and written otherwise: the stage turns each vertex about x, then y,
// then z, one plane rotation at a time, and moves it last, as the instructions
// read; directions take the same turns and no move. worldMatrix, which the stage
// no longer needs, is the product built from the left, ((T Rz) Ry) Rx.
export const differs = 'vertices turned one axis at a time with plane rotations; the matrix multiplied from the left';
export const changes = [
  [`  const R = multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])));
  return multiply(translation(translate[0], translate[1], translate[2]), R);`, `  const TRz = multiply(translation(translate[0], translate[1], translate[2]), rotationZ(rotate[2]));
  return multiply(multiply(TRz, rotationY(rotate[1])), rotationX(rotate[0]));`],
  [`    const W = worldMatrix(o.worldRotate, o.worldTranslate);
    const first = 3 * o.firstVertex, end = 3 * (o.firstVertex + o.vertexCount);
    const p = frame.positions;
    for (let i = first; i < end; i += 3) {
      transformPoint(q, W, p[i], p[i + 1], p[i + 2]);
      p[i] = q[0];
      p[i + 1] = q[1];
      p[i + 2] = q[2];
    }
    turn(frame.normals, W, first, end);
    turn(frame.tangents, W, first, end);`, `    const first = 3 * o.firstVertex, end = 3 * (o.firstVertex + o.vertexCount);
    const turns = [0, 1, 2].map((axis) => ({ axis, c: Math.cos(radians(o.worldRotate[axis])), s: Math.sin(radians(o.worldRotate[axis])) }));
    const p = frame.positions;
    for (let i = first; i < end; i += 3) {
      for (const t of turns) planeTurn(p, i, t);
      for (let k = 0; k < 3; k++) p[i + k] += o.worldTranslate[k];
    }
    for (const d of [frame.normals, frame.tangents]) {
      if (d.length === 0) continue;
      for (let i = first; i < end; i += 3) {
        for (const t of turns) planeTurn(d, i, t);
        normalize(q, [d[i], d[i + 1], d[i + 2]]);
        d.set(q, i);
      }
    }`],
  [`function turn(d, W, first, end) {
  if (d.length === 0) return;
  for (let i = first; i < end; i += 3) {
    normalize(q, transformDirection(q, W, d[i], d[i + 1], d[i + 2]));
    d[i] = q[0];
    d[i + 1] = q[1];
    d[i + 2] = q[2];
  }
}`, `// About x, y turns towards z; about y, z towards x; about z, x towards y.
function planeTurn(v, i, { axis, c, s }) {
  const a = i + ((axis + 1) % 3), b = i + ((axis + 2) % 3);
  const x = v[a], y = v[b];
  v[a] = c * x - s * y;
  v[b] = s * x + c * y;
}`],
];
