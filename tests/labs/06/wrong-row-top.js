// Each edge's x taken where it crosses the top of the row (y) instead of the
// row's centre line (y + 1/2): every edge sits half a row too high, and each span
// is that much too wide or too narrow on a slanted edge.
export const changes = [['return { x: f32(a.x + f32(f32(row + 0.5 - a.y) * dxdy)), dxdy };', 'return { x: f32(a.x + f32(f32(row - a.y) * dxdy)), dxdy };']];
