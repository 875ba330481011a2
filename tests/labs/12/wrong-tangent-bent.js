// The interpolated tangent used as it is, only normalised: where it leans off the
// surface the normal is tilted along the wrong direction, and by the wrong amount.
export const changes = [[
  `for (let k = 0; k < 3; k++) T[k] -= nt * N[k];\n`,
  ``,
]];
