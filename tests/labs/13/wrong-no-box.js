// Every centre of the framebuffer tested against every triangle: the same
// picture, and work proportional to the framebuffer per triangle. Quick on
// the 96x64 fan, far too slow on the teapots.
export const changes = [
  ['const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8), maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);',
    'const minX = 0, maxX = width - 1;'],
  ['const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8), maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);',
    'const minY = 0, maxY = height - 1;'],
];
