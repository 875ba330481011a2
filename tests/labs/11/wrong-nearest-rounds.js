// The nearest texel found by rounding instead of by floor: texel i is taken
// from i - 1/2 to i + 1/2, so every texel is shifted half a texel down and
// to the left, and the last one of each row shows only half as wide.
export const changes = [
  [`  const i = index(Math.floor(wrap(u, t.wrap) * t.width), t.width, t.wrap);
  const j = index(Math.floor(wrap(v, t.wrap) * t.height), t.height, t.wrap);`,
   `  const i = index(Math.round(wrap(u, t.wrap) * t.width), t.width, t.wrap);
  const j = index(Math.round(wrap(v, t.wrap) * t.height), t.height, t.wrap);`],
];
