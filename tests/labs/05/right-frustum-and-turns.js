// Correct, and written otherwise: the matrix of glFrustum, from the near plane's
// half height and half width; the divide as one multiplication by 1/w; and the
// orbit as turns of the eye's offset: about y by rotating x and z, then up by
// rescaling the level part and the height, the elevation found with atan2.
export const differs = 'the glFrustum form of the matrix, the divide by multiplying with 1/w, the orbit as a turn of the offset and a rescale';
export const changes = [
  [`  // The top of the view is at y = z tan(fovY / 2).
  const f = 1 / Math.tan((fovY * Math.PI) / 360);
  const depth = near - far;
  return [
    f / aspect, 0, 0, 0,
    0, f, 0, 0,
    0, 0, (far + near) / depth, -1,
    0, 0, (2 * far * near) / depth, 0,
  ];`, `  // The near plane's window: top = n tan(fovY / 2), right = top aspect.
  const top = near * Math.tan((fovY / 2) * (Math.PI / 180));
  const right = top * aspect;
  const m = new Array(16).fill(0);
  m[0] = near / right;
  m[5] = near / top;
  m[10] = -(far + near) / (far - near);
  m[11] = -1;
  m[14] = -2 * far * near / (far - near);
  return m;`],
  [`  const w = clip[3];
  const x = clip[0] / w, y = clip[1] / w, z = clip[2] / w;
  out[0] = (x * 0.5 + 0.5) * width;
  out[1] = (0.5 - y * 0.5) * height; // y up becomes rows down
  out[2] = z * 0.5 + 0.5;
  out[3] = 1 / w;`, `  const inv = 1 / clip[3];
  out[0] = ((clip[0] * inv + 1) / 2) * width;
  out[1] = ((1 - clip[1] * inv) / 2) * height;
  out[2] = (clip[2] * inv + 1) / 2;
  out[3] = inv;`],
  [`  const { eye, target } = camera;
  const d = eye.map((e, k) => e - target[k]);
  const distance = Math.hypot(d[0], d[1], d[2]);
  // Azimuth about y, 0 on the +z side; elevation above level.
  let azimuth = Math.atan2(d[0], d[2]);
  let elevation = Math.asin(d[1] / distance);
  azimuth -= dx * 0.5 * DEG;
  elevation += dy * 0.5 * DEG;
  elevation = Math.min(LIMIT, Math.max(-LIMIT, elevation));
  const level = distance * Math.cos(elevation);
  return {
    eye: [
      target[0] + level * Math.sin(azimuth),
      target[1] + distance * Math.sin(elevation),
      target[2] + level * Math.cos(azimuth),
    ],
    target: [...target],
    up: [0, 1, 0],
  };`, `  const { eye, target } = camera;
  const [x, y, z] = eye.map((e, k) => e - target[k]);
  // Turning the azimuth back by a: (x, z) rotated about y by -a.
  const a = dx * 0.5 * DEG, ca = Math.cos(a), sa = Math.sin(a);
  const tx = x * ca - z * sa, tz = z * ca + x * sa;
  // Then up: the level part and the height, for the new elevation.
  const level = Math.hypot(tx, tz), distance = Math.hypot(level, y);
  const up = Math.min(LIMIT, Math.max(-LIMIT, Math.atan2(y, level) + dy * 0.5 * DEG));
  const k = (distance * Math.cos(up)) / level;
  return {
    eye: [target[0] + k * tx, target[1] + distance * Math.sin(up), target[2] + k * tz],
    target: [...target],
    up: [0, 1, 0],
  };`],
];
