// Pixels sampled at their top-left corners instead of their centres: the
// picture is off by half a pixel, which shows on the smallest triangles first.
export const changes = [['const px = 256 * x + 128;', 'const px = 256 * x;'], ['const py = 256 * y + 128;', 'const py = 256 * y;']];
