// The corners' depths read before the winding is turned round: for a triangle
// that arrives the other way round, b and c trade places and their depths do
// not, so its plane is tilted the wrong way and it wins pixels where it lies
// behind.
export const changes = [
  ['  let area = edge(ax, ay, bx, by, cx, cy);', '  const za = frame.screenZ[a], zb = frame.screenZ[b], zc = frame.screenZ[c];\n  let area = edge(ax, ay, bx, by, cx, cy);'],
  ['  const za = frame.screenZ[a];\n  const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;', '  const dzb = (zb - za) / area, dzc = (zc - za) / area;'],
];
