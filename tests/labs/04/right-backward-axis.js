// Correct, and written otherwise: the look-at of gluLookAt's derivation, from the
// backward axis (eye minus target) and right = up x backward; culling by the ray
// from the face's centre to the eye; the normal from the edges b - a and c - b;
// and the painter's order by an insertion sort on the centres' depth.
export const differs = 'look-at from the backward axis, culling by the ray to the centre, the normal from edges ab and bc, an insertion sort';
export const changes = [
  [`  const forward = normalize([0, 0, 0], subtract([0, 0, 0], target, eye));
  const right = normalize([0, 0, 0], cross([0, 0, 0], forward, up));
  const trueUp = cross([0, 0, 0], right, forward);
  return [
    right[0], trueUp[0], -forward[0], 0,
    right[1], trueUp[1], -forward[1], 0,
    right[2], trueUp[2], -forward[2], 0,
    -dot(right, eye), -dot(trueUp, eye), dot(forward, eye), 1,
  ];`, `  // z of view space points back from the target to the eye.
  const back = normalize([0, 0, 0], subtract([0, 0, 0], eye, target));
  const right = normalize([0, 0, 0], cross([0, 0, 0], up, back));
  const trueUp = cross([0, 0, 0], back, right);
  const axes = [right, trueUp, back];
  const m = [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1];
  axes.forEach((axis, r) => {
    for (let c = 0; c < 3; c++) m[4 * c + r] = axis[c];
    m[12 + r] = -dot(axis, eye);
  });
  return m;`],
  [`  cross(n, subtract(ab, b, a), subtract(ac, c, a));
  // Perspective: the normal points back at the eye, at the origin.
  // Orthographic: every ray runs along -z, so the normal faces +z.
  if (projection === 'orthographic') return n[2] > 0;
  return dot(n, a) < 0;`, `  cross(n, subtract(ab, b, a), subtract(ac, c, b));
  if (projection === 'orthographic') return n[2] > 0;
  // From the face's centre to the eye at the origin: -centre.
  const toEye = [0, 1, 2].map((k) => -(a[k] + b[k] + c[k]) / 3);
  return dot(n, toEye) > 0;`],
  [`  // View z is negative in front of the eye: the smallest is the farthest.
  const sorted = [...frame.visible].sort((s, t) => depth(frame, s) - depth(frame, t));
  frame.visible.set(sorted);`, `  const v = frame.visible;
  // Insertion sort, farthest (most negative z) first.
  for (let i = 1; i < v.length; i++) {
    const t = v[i], key = depth(frame, t);
    let j = i - 1;
    while (j >= 0 && depth(frame, v[j]) > key) {
      v[j + 1] = v[j];
      j--;
    }
    v[j + 1] = t;
  }`],
  [`    cross(normal, subtract(ab, b, a), subtract(ac, c, a));`, `    cross(normal, subtract(ab, b, a), subtract(ac, c, b));`],
];
