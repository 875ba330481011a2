// The channels are not capped at 1: a vertex in a bright highlight keeps
// its 1.3, and the raster stage blends it across the face, so the
// highlight bleeds further over its faces than it should.
export const changes = [[`  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
}`, `}`]];
