// Only the near and far planes are clipped, the sides left to the
// raster stage's box: a corner 10^7 pixels off screen is handed on.
export const changes = [[`  const crossing = outcode(a, guard) | outcode(b, guard) | outcode(c, guard);`, `  const crossing = (outcode(a, guard) | outcode(b, guard) | outcode(c, guard)) & ((1 << NEAR) | (1 << FAR));`]];
