// The slope along x used for v and the slope along y for u: the bricks' vertical
// mortar lights as if it ran across, and the other way round.
export const changes = [[
  `N[k] -= BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);`,
  `N[k] -= BUMP_SCALE * (slope[1] * T[k] + slope[0] * handedness * B[k]);`,
]];
