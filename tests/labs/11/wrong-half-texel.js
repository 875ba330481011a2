// Bilinear weights taken from texel corners instead of centres: the picture
// shifts by half a texel.
export const changes = [
  [
    `  const x = wrap(u, t.wrap) * t.width - 0.5, y = wrap(v, t.wrap) * t.height - 0.5;`,
    `  const x = wrap(u, t.wrap) * t.width, y = wrap(v, t.wrap) * t.height;`,
  ],
];
