// The slope added to the normal instead of taken from it: the normal leans
// towards the rise instead of away, and bumps look dented.
export const changes = [[
  `for (let k = 0; k < 3; k++) N[k] -= BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);`,
  `for (let k = 0; k < 3; k++) N[k] += BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);`,
]];
