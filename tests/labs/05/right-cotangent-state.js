// Correct, and written otherwise: the scale as the cotangent cos/sin of half
// the field of view, the matrix filled element by element; the viewport as
// pixel = (ndc + 1) / 2 per axis through one helper; and the orbit as a
// camera state (azimuth, elevation, distance) read out, changed and put back.
export const differs = 'the cotangent by cos/sin, the matrix set element by element, one viewport helper, the orbit through a state object';
export const changes = [
  [`  // The top of the view is at y = z tan(fovY / 2).
  const f = 1 / Math.tan((fovY * Math.PI) / 360);
  const depth = near - far;
  return [
    f / aspect, 0, 0, 0,
    0, f, 0, 0,
    0, 0, (far + near) / depth, -1,
    0, 0, (2 * far * near) / depth, 0,
  ];`, `  const half = (fovY * DEG) / 2;
  const s = Math.cos(half) / Math.sin(half);
  const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  const set = (r, c, v) => (m[4 * c + r] = v);
  set(0, 0, s / aspect);
  set(1, 1, s);
  set(2, 2, (near + far) / (near - far));
  set(2, 3, (2 * near * far) / (near - far));
  set(3, 2, -1);
  set(3, 3, 0);
  return m;`],
  [`  const w = clip[3];
  const x = clip[0] / w, y = clip[1] / w, z = clip[2] / w;
  out[0] = (x * 0.5 + 0.5) * width;
  out[1] = (0.5 - y * 0.5) * height; // y up becomes rows down
  out[2] = z * 0.5 + 0.5;
  out[3] = 1 / w;`, `  const w = clip[3];
  // -1 .. 1 to 0 .. 1; y counted from the top.
  const unit = (ndc) => (ndc + 1) / 2;
  out[0] = unit(clip[0] / w) * width;
  out[1] = unit(-clip[1] / w) * height;
  out[2] = unit(clip[2] / w);
  out[3] = 1 / w;`],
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
  };`, `  const state = readOrbit(camera.eye, camera.target);
  state.azimuth -= dx * 0.5 * DEG;
  state.elevation = Math.max(-LIMIT, Math.min(LIMIT, state.elevation + dy * 0.5 * DEG));
  return { eye: placeEye(state, camera.target), target: camera.target.slice(), up: [0, 1, 0] };
}

function readOrbit(eye, target) {
  const x = eye[0] - target[0], y = eye[1] - target[1], z = eye[2] - target[2];
  return { azimuth: Math.atan2(x, z), elevation: Math.atan2(y, Math.hypot(x, z)), distance: Math.hypot(x, y, z) };
}

function placeEye({ azimuth, elevation, distance }, target) {
  const c = Math.cos(elevation);
  return [Math.sin(azimuth) * c, Math.sin(elevation), Math.cos(azimuth) * c].map((u, k) => target[k] + distance * u);`],
];
