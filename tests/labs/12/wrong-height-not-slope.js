// The normal tilted by the height itself rather than by its slope: even a flat
// height map, all one level, leans every normal the same way.
export const changes = [[
  `  out[0] = (h10 - h00) * (1 - f.fy) + (h11 - h01) * f.fy;
  out[1] = (h01 - h00) * (1 - f.fx) + (h11 - h10) * f.fx;`,
  `  out[0] = h00;
  out[1] = h00;`,
]];
