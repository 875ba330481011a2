// Lab 6: Triangle rasterization. The raster stage as a DDA scanline
// rasterizer: walk each triangle's edges down one scanline at a
// time, and fill the span between them.
//
// Pixel (x, y) has its centre at (x + 0.5, y + 0.5), y down. A pixel
// belongs to a triangle when its centre is inside; a centre exactly
// on an edge goes to one triangle only (the instructions say which).

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

const corner = new Float32Array(12); // x, y, z, 1/w of each corner

function drawTriangle(frame, i) {
  // The corners in pixels, sorted from the top: a above m above c.
  frame.getScreenTriangle(i, corner);
  const [a, m, c] = [0, 1, 2]
    .map((k) => ({ x: corner[4 * k], y: corner[4 * k + 1] }))
    .sort((p, q) => p.y - q.y);
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  const colour = frame.rgba(f[id], f[id + 1], f[id + 2]);

  // TODO: the rows whose centres lie in [a.y, c.y); on each, the x of
  // the long edge a -> c and of the short side (a -> m above m, m ->
  // c below), stepped by dx/dy from one row to the next; then the
  // span between them.
}

/** Fills row y from the left edge at xl to the right edge at xr. */
function span(frame, y, xl, xr, colour) {
  // TODO: the pixels whose centres lie in [xl, xr), inside the
  // framebuffer.
}
