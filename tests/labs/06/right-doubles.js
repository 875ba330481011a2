// Correct, and written otherwise: in doubles rather than float, one loop over
// every row that picks the short side by the row, and each edge's x worked out
// from its own upper corner at every row rather than stepped. A centre within
// 1e-5 pixel of an edge may fall the other way than in the reference's float.
export const differs = 'doubles, one row loop, each x evaluated at its row instead of stepped';
export const changes = [
  ['const firstCentre = (c) => Math.ceil(f32(c - 0.5));', 'const firstCentre = (c) => Math.ceil(c - 0.5);'],
  [`  const top = Math.max(firstCentre(a.y), 0);
  const middle = Math.min(Math.max(firstCentre(m.y), top), frame.height);
  const end = Math.min(firstCentre(c.y), frame.height);
  const long = edgeAt(a, c, top);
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
  half(middle, end, m, c);`, `  // x where the edge p -> q crosses the centre line of row y.
  const xAt = (p, q, y) => p.x + (y + 0.5 - p.y) * ((q.x - p.x) / (q.y - p.y));
  const below = firstCentre(m.y);
  for (let y = Math.max(firstCentre(a.y), 0), end = Math.min(firstCentre(c.y), frame.height); y < end; y++) {
    const long = xAt(a, c, y), short = y < below ? xAt(a, m, y) : xAt(m, c, y);
    span(frame, y, midRight ? long : short, midRight ? short : long, colour);
  }`],
];
