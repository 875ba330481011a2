// Correct, and written otherwise: the box's first and last centres by division
// and rounding instead of shifts (the first column at or right of X is
// ceil((X - 128) / 256), the last floor((X - 128) / 256)), the edge functions
// worked out once at the box's corner and stepped, whole numbers all the way, and
// the columns walked right to left.
export const differs = 'the box by Math.ceil and Math.floor, edge functions stepped both ways, columns right to left';
export const changes = [
  ['const firstCentre = (v) => (v + 127) >> 8;\nconst lastCentre = (v) => (v - 128) >> 8;',
   'const firstCentre = (v) => Math.ceil((v - 128) / 256);\nconst lastCentre = (v) => Math.floor((v - 128) / 256);'],
  [`  for (let y = minY; y <= maxY; y++) {
    const py = 256 * y + 128;
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128;
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);`,
  `  // One pixel right adds -256 (qy - py) to the edge p -> q, one row down 256 (qx - px).
  const right0 = -256 * (cy - by), right1 = -256 * (ay - cy), right2 = -256 * (by - ay);
  const down0 = 256 * (cx - bx), down1 = 256 * (ax - cx), down2 = 256 * (bx - ax);
  const px0 = 256 * maxX + 128, py0 = 256 * minY + 128;
  let r0 = edge(bx, by, cx, cy, px0, py0), r1 = edge(cx, cy, ax, ay, px0, py0), r2 = edge(ax, ay, bx, by, px0, py0);
  for (let y = minY; y <= maxY; y++, r0 += down0, r1 += down1, r2 += down2) {
    for (let x = maxX, e0 = r0, e1 = r1, e2 = r2; x >= minX; x--, e0 -= right0, e1 -= right1, e2 -= right2) {`],
];
