// Lab 6, solved as a student would: sort the corners by y, walk the
// long edge and the short side down the rows by dx/dy, fill each span.
// In float, as the reference steps, so the rounding matches too.
const f32 = Math.fround;

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

const corner = new Float32Array(12);

// The first row (or column) whose centre is at or after c: centres at
// k + 0.5, so k >= c - 0.5.
const firstCentre = (c) => Math.ceil(f32(c - 0.5));

/** Edge a -> b (a above b) at the centre of row `row`, and its step per row. */
function edgeAt(a, b, row) {
  const dxdy = f32(f32(b.x - a.x) / f32(b.y - a.y));
  return { x: f32(a.x + f32(f32(row + 0.5 - a.y) * dxdy)), dxdy };
}

function drawTriangle(frame, i) {
  frame.getScreenTriangle(i, corner);
  const [a, m, c] = [0, 1, 2]
    .map((k) => ({ x: corner[4 * k], y: corner[4 * k + 1] }))
    .sort((p, q) => p.y - q.y);
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  const colour = frame.rgba(f[id], f[id + 1], f[id + 2]);
  const area = (m.x - a.x) * (c.y - a.y) - (m.y - a.y) * (c.x - a.x);
  if (area === 0) return; // a line or a point covers no centre
  const midRight = area > 0;

  const top = Math.max(firstCentre(a.y), 0);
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
  half(middle, end, m, c);
}

function span(frame, y, xl, xr, colour) {
  const x0 = Math.max(firstCentre(xl), 0), x1 = Math.min(firstCentre(xr), frame.width);
  const row = y * frame.width;
  for (let x = x0; x < x1; x++) frame.color[row + x] = colour;
}
