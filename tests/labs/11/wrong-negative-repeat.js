// Repeat by the remainder operator: % keeps the sign, so coordinates below zero
// land outside [0, 1] and texel numbers go negative.
export const changes = [
  [
    `  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : u - Math.floor(u);`,
    `  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : u % 1;`,
  ],
  [
    `  return mode === 'clamp' ? Math.min(Math.max(i, 0), n - 1) : ((i % n) + n) % n;`,
    `  return mode === 'clamp' ? Math.min(Math.max(i, 0), n - 1) : i % n;`,
  ],
];
