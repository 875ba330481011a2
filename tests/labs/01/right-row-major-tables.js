// Correct, and written otherwise: each matrix laid out as rows on the page, the
// way the textbook prints it, and turned into the frame's column-major order by
// one function; the product as a sum over k with reduce; the object's matrix
// built up step by step, each step multiplied on the left.
export const differs = 'matrices written as row tables and flattened column-major, the product by reduce, the composition step by step';
export const changes = [
  [`export function scaling(sx, sy, sz) {
  const m = identity();
  m[0] = sx;
  m[5] = sy;
  m[10] = sz;
  return m;
}`, `// Rows as printed, to the frame's column-major 16 numbers.
function fromRows(rows) {
  const m = [];
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) m.push(rows[r][c]);
  return m;
}

export function scaling(sx, sy, sz) {
  return fromRows([[sx, 0, 0, 0], [0, sy, 0, 0], [0, 0, sz, 0], [0, 0, 0, 1]]);
}`],
  [`const radians = (degrees) => (degrees * Math.PI) / 180;`, `const PER_DEGREE = Math.PI / 180;
const radians = (degrees) => degrees * PER_DEGREE;`],
  [`  const m = identity();
  m[5] = c; m[9] = -s;
  m[6] = s; m[10] = c;
  return m;`, `  return fromRows([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]);`],
  [`  const m = identity();
  m[0] = c; m[8] = s;
  m[2] = -s; m[10] = c;
  return m;`, `  return fromRows([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]);`],
  [`  const m = identity();
  m[0] = c; m[4] = -s;
  m[1] = s; m[5] = c;
  return m;`, `  return fromRows([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);`],
  [`  const m = identity();
  m[12] = tx;
  m[13] = ty;
  m[14] = tz;
  return m;`, `  return fromRows([[1, 0, 0, tx], [0, 1, 0, ty], [0, 0, 1, tz], [0, 0, 0, 1]]);`],
  [`  const m = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) m[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return m;`, `  const at = (m, r, c) => m[4 * c + r];
  return Array.from({ length: 16 }, (_, i) => {
    const r = i % 4, c = Math.floor(i / 4);
    return [0, 1, 2, 3].reduce((sum, k) => sum + at(a, r, k) * at(b, k, c), 0);
  });`],
  [`  const S = scaling(scale[0], scale[1], scale[2]);
  const R = multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])));
  const T = translation(translate[0], translate[1], translate[2]);
  return multiply(T, multiply(R, S));`, `  // Each step is applied after the ones before: multiplied on the left.
  let M = scaling(scale[0], scale[1], scale[2]);
  M = multiply(rotationX(rotate[0]), M);
  M = multiply(rotationY(rotate[1]), M);
  M = multiply(rotationZ(rotate[2]), M);
  return multiply(translation(translate[0], translate[1], translate[2]), M);`],
];
