// Correct, written otherwise: the edge functions stepped from pixel to pixel
// (exact: they are integers), the weights k from the 1/w-weighted edge values
// without dividing by the area first, and the nearest texel found from the
// whole coordinate, its texel number wrapped instead of the coordinate.
export const differs = 'edge functions stepped incrementally; nearest wraps the texel number, not the coordinate';
export const changes = [
  [`  for (let y = minY; y <= maxY; y++) {
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128, py = 256 * y + 128;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);`,
   `  // edge(a, b) grows by 256 (ay - by) a pixel to the right, 256 (bx - ax) a row down.
  const left = 256 * minX + 128, top = 256 * minY + 128;
  let r0 = edge(bx, by, cx, cy, left, top), r1 = edge(cx, cy, ax, ay, left, top), r2 = edge(ax, ay, bx, by, left, top);
  for (let y = minY; y <= maxY; y++, r0 += 256 * (cx - bx), r1 += 256 * (ax - cx), r2 += 256 * (bx - ax)) {
    let e0 = r0 - 256 * (by - cy), e1 = r1 - 256 * (cy - ay), e2 = r2 - 256 * (ay - by);
    for (let x = minX; x <= maxX; x++) {
      e0 += 256 * (by - cy);
      e1 += 256 * (cy - ay);
      e2 += 256 * (ay - by);`],
  [`      const q0 = (e0 / area) * wa, q1 = (e1 / area) * wb, q2 = (e2 / area) * wc;`,
   `      const q0 = e0 * wa, q1 = e1 * wb, q2 = e2 * wc;`],
  [`  const i = index(Math.floor(wrap(u, t.wrap) * t.width), t.width, t.wrap);
  const j = index(Math.floor(wrap(v, t.wrap) * t.height), t.height, t.wrap);`,
   `  const repeat = t.wrap === 'repeat';
  const i = index(Math.floor((repeat ? u : wrap(u, t.wrap)) * t.width), t.width, t.wrap);
  const j = index(Math.floor((repeat ? v : wrap(v, t.wrap)) * t.height), t.height, t.wrap);`],
];
