// Whole triangles rejected against the guard band instead of the screen's
// own volume: a triangle wholly beside the screen but inside the band is
// handed on to be drawn, and the raster stage walks it for nothing.
export const changes = [[`  if (outcode(a, 1) & outcode(b, 1) & outcode(c, 1)) return;`, `  if (outcode(a, guard) & outcode(b, guard) & outcode(c, guard)) return;`]];
