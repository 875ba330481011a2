// Clamped texel numbers kept from going below 0 but not from reaching the
// width: at u = 1 (every coordinate past the edge, once clamped) the
// bilinear footprint's right texel is number W, the first texel of the next
// row, so the edge of a clamped texture bleeds in colours from elsewhere.
export const changes = [
  [`  return mode === 'clamp' ? Math.min(Math.max(i, 0), n - 1) : ((i % n) + n) % n;`,
   `  return mode === 'clamp' ? Math.max(i, 0) : ((i % n) + n) % n;`],
];
