// World rotation taken for an object's own turn: each object turned about its own
// centre and then moved, so an object the object stage put off the origin spins in
// place instead of going round the origin.
export const changes = [
  ['    const p = frame.positions;\n', '    const p = frame.positions;\n    const [cx, cy, cz] = centre(p, first, end);\n'],
  ['      transformPoint(q, W, p[i], p[i + 1], p[i + 2]);\n      p[i] = q[0];\n      p[i + 1] = q[1];\n      p[i + 2] = q[2];',
   '      transformPoint(q, W, p[i] - cx, p[i + 1] - cy, p[i + 2] - cz);\n      p[i] = q[0] + cx;\n      p[i + 1] = q[1] + cy;\n      p[i + 2] = q[2] + cz;'],
  ['function turn(d, W, first, end) {', 'function centre(p, first, end) {\n  const c = [0, 0, 0];\n  for (let i = first; i < end; i += 3) for (let k = 0; k < 3; k++) c[k] += (3 * p[i + k]) / (end - first);\n  return c;\n}\n\nfunction turn(d, W, first, end) {'],
];
