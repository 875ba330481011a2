// Clamp treated as repeat: outside [0, 1] the texture starts over instead of
// stretching its edge texels.
export const changes = [
  [
    `  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : u - Math.floor(u);`,
    `  return u - Math.floor(u);`,
  ],
  [
    `  return mode === 'clamp' ? Math.min(Math.max(i, 0), n - 1) : ((i % n) + n) % n;`,
    `  return ((i % n) + n) % n;`,
  ],
];
