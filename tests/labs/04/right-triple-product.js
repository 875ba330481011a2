// Correct, and written otherwise: the view matrix as the rotation times a
// translation to the eye, multiplied out; culling by the triple product
// a . (b x c), which equals (b - a) x (c - a) . a, and by the 2D cross product in
// orthographic; the painter's sort on keys worked out once; each face turned to
// the eye by its normal against its centre.
export const differs = 'lookAt as R T(-eye), culling by the triple product and the 2D cross, a sort on precomputed keys, the flip by the centre';
export const changes = [
  [`  const trueUp = cross([0, 0, 0], right, forward);
  return [
    right[0], trueUp[0], -forward[0], 0,
    right[1], trueUp[1], -forward[1], 0,
    right[2], trueUp[2], -forward[2], 0,
    -dot(right, eye), -dot(trueUp, eye), dot(forward, eye), 1,
  ];`, `  const trueUp = cross([0, 0, 0], right, forward);
  const rows = [right, trueUp, forward.map((f) => -f)];
  // V = R T(-eye): column c of R for c < 3, and R (-eye) last.
  const V = new Array(16).fill(0);
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) V[4 * c + r] = rows[r][c];
    V[12 + r] = -(rows[r][0] * eye[0] + rows[r][1] * eye[1] + rows[r][2] * eye[2]);
  }
  V[15] = 1;
  return V;`],
  [`  cross(n, subtract(ab, b, a), subtract(ac, c, a));
  // Perspective: the normal points back at the eye, at the origin.
  // Orthographic: every ray runs along -z, so the normal faces +z.
  if (projection === 'orthographic') return n[2] > 0;
  return dot(n, a) < 0;`, `  // Orthographic: the winding of the corners' x, y as the eye sees them.
  if (projection === 'orthographic') return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0;
  // Perspective: (b - a) x (c - a) . a is the triple product a . (b x c).
  return dot(a, cross(n, b, c)) < 0;`],
  [`  // View z is negative in front of the eye: the smallest is the farthest.
  const sorted = [...frame.visible].sort((s, t) => depth(frame, s) - depth(frame, t));
  frame.visible.set(sorted);`, `  const v = frame.visible;
  const keys = new Float64Array(frame.triangleCount);
  for (const t of v) keys[t] = depth(frame, t);
  // Farthest (most negative z) first.
  const order = Array.from(v).sort((s, t) => keys[s] - keys[t]);
  for (let i = 0; i < order.length; i++) v[i] = order[i];`],
  [`    if (!facesTheEye(a, b, c, frame.camera.projection)) for (let k = 0; k < 3; k++) normal[k] = -normal[k];
    for (let k = 0; k < 3; k++) centre[k] = (a[k] + b[k] + c[k]) / 3;`, `    for (let k = 0; k < 3; k++) centre[k] = (a[k] + b[k] + c[k]) / 3;
    // Towards the eye: against the ray to the centre, or +z in orthographic.
    const away = frame.camera.projection === 'orthographic' ? normal[2] < 0 : dot(normal, centre) > 0;
    if (away) for (let k = 0; k < 3; k++) normal[k] = -normal[k];`],
];
