// The depth worked out in float, every step rounded: two triangles on one plane
// no longer get the same depth at a pixel they share, and the later one wins it
// wherever its roundings come out lower (z-fighting).
export const changes = [
  ['const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;', 'const dzb = f32(f32(frame.screenZ[b] - za) / area), dzc = f32(f32(frame.screenZ[c] - za) / area);'],
  ['const z = f32(za + (e1 * dzb + e2 * dzc));', 'const z = f32(za + f32(f32(e1 * dzb) + f32(e2 * dzc)));'],
];
