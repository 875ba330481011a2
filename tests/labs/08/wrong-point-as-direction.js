// A point light taken for a directional one: its position used as the
// direction towards it, the same from every vertex, so the light no longer
// falls off round the surface as it does from a lamp close by.
export const changes = [[`    if (light.kind === 'directional') {
      toLight[0] = L[0];
      toLight[1] = L[1];
      toLight[2] = L[2];
    } else {
      normalize(toLight, subtract(toLight, L, p));
    }`, `    normalize(toLight, L);`]];
