// +v taken to run along cross(n, t) on every triangle: wherever the uv layout is
// mirrored, the slope along v tilts the normal the wrong way.
export const changes = [[
  `handedness = dot(cross(B, N, T), dPdv) < 0 ? -1 : 1;`,
  `handedness = 1;`,
]];
