// The vector to the light points from the light to the surface: the
// side facing the light is dark and the far side lit.
export const changes = [
  [`      toLight[0] = L[0];
      toLight[1] = L[1];
      toLight[2] = L[2];`, `      toLight[0] = -L[0];
      toLight[1] = -L[1];
      toLight[2] = -L[2];`],
  [`normalize(toLight, subtract(toLight, L, p));`, `normalize(toLight, subtract(toLight, p, L));`],
];
