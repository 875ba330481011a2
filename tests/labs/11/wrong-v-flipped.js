// v read from the bottom row up: the picture upside down on the surface.
export const changes = [
  [
    `  const j = index(Math.floor(wrap(v, t.wrap) * t.height), t.height, t.wrap);`,
    `  const j = index(Math.floor((1 - wrap(v, t.wrap)) * t.height), t.height, t.wrap);`,
  ],
];
