// The slope taken as the difference of the two texels along the bottom row
// and the left column of the footprint only, not blended across it: the
// tilt jumps from texel to texel instead of turning smoothly, and is wrong
// wherever the height changes along the other axis too.
export const changes = [[`  out[0] = (h10 - h00) * (1 - f.fy) + (h11 - h01) * f.fy;
  out[1] = (h01 - h00) * (1 - f.fx) + (h11 - h10) * f.fx;`, `  out[0] = h10 - h00;
  out[1] = h01 - h00;`]];
