// Correct, and written otherwise: an edge walker per edge (its x at the current
// row and its step), the left and right walkers chosen once by the side of the
// middle corner, the middle corner tested by the cross product written the other
// way round, and the pixels written with frame.setPixel.
export const differs = 'edge walkers swapped in at the middle row, the side test as (c - a) x (m - a) < 0, pixels by setPixel';
export const changes = [
  [`  const area = (m.x - a.x) * (c.y - a.y) - (m.y - a.y) * (c.x - a.x);
  if (area === 0) return; // a line or a point covers no centre
  const midRight = area > 0;
`, `  const turn = (c.x - a.x) * (m.y - a.y) - (c.y - a.y) * (m.x - a.x);
  if (turn === 0) return; // a line or a point covers no centre
  const midRight = turn < 0;
`],
  [`  const long = edgeAt(a, c, top);
  const half = (y0, y1, from, to) => {
    if (y0 >= y1) return;
    const short = edgeAt(from, to, y0);
    for (let y = y0; y < y1; y++) {
      if (midRight) span(frame, y, long.x, short.x, colour);
      else span(frame, y, short.x, long.x, colour);
      long.x = f32(long.x + long.dxdy);
      short.x = f32(short.x + short.dxdy);
    }
  };
  half(top, middle, a, m);
  half(middle, end, m, c);`, `  const long = edgeAt(a, c, top);
  let short = edgeAt(a, m, top);
  for (let y = top; y < end; y++) {
    if (y === middle) short = edgeAt(m, c, middle);
    const [left, right] = midRight ? [long, short] : [short, long];
    span(frame, y, left.x, right.x, colour);
    long.x = f32(long.x + long.dxdy);
    short.x = f32(short.x + short.dxdy);
  }`],
  [`  const row = y * frame.width;
  for (let x = x0; x < x1; x++) frame.color[row + x] = colour;`, `  for (let x = x0; x < x1; x++) frame.setPixel(x, y, colour);`],
];
