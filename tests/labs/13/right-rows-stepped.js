// Correct, and written otherwise: the edge functions worked out once per
// triangle, at the box's first centre, and stepped down the rows as well as
// along them (one row down adds 256 (bx - ax) to edge a -> b): whole numbers all
// the way, so every step is exact. The test written as "not nearer: skip".
export const differs = 'edge functions stepped down the rows too, from one evaluation per triangle';
export const changes = [
  ['  const step0 = -(cy - by) * 256, step1 = -(ay - cy) * 256, step2 = -(by - ay) * 256;', `  const step0 = -(cy - by) * 256, step1 = -(ay - cy) * 256, step2 = -(by - ay) * 256;
  const down0 = (cx - bx) * 256, down1 = (ax - cx) * 256, down2 = (bx - ax) * 256;
  const px = 256 * minX + 128, py = 256 * minY + 128;
  let row0 = edge(bx, by, cx, cy, px, py), row1 = edge(cx, cy, ax, ay, px, py), row2 = edge(ax, ay, bx, by, px, py);`],
  [`  for (let y = minY; y <= maxY; y++) {
    const px = 256 * minX + 128, py = 256 * y + 128;
    let e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);`, `  for (let y = minY; y <= maxY; y++, row0 += down0, row1 += down1, row2 += down2) {
    let e0 = row0, e1 = row1, e2 = row2;`],
  ['      if (!(z < depth[p])) continue;', '      if (z >= depth[p]) continue;'],
];
