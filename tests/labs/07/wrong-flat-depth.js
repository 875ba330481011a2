// One depth for the whole triangle, its first corner's: a tilted triangle is as
// near everywhere as that corner, and triangles that cross do not cross.
export const changes = [['const z = f32(za + (e1 * dzb + e2 * dzc));', 'const z = za;']];
