// The half-space raster stage of raster-halfspace.js, the same algorithm step for
// step, written with the frame's accessors instead of its arrays (the paper's
// Figure 6 style): each drawn triangle is read with getScreenTriangle and each
// pixel written with setPixel. Clearer to read; the performance lab measures what
// it costs (bench/student-raster.mjs). The picture is the same to the bit.
const tri = new Float32Array(12); // x, y (pixels), window z, 1/w for each corner: made once, not per frame

export default function raster(frame) {
  const { width, height, depth, drawTris } = frame;
  const flat = frame.shading === 'flat';
  const faceColors = frame.faceColors,
    colors = frame.colors;

  for (let t = 0; t < frame.drawCount; t++) {
    frame.getScreenTriangle(t, tri);
    let a = drawTris[3 * t],
      b = drawTris[3 * t + 1],
      c = drawTris[3 * t + 2];
    // Back to the 24.8 fixed point the screen stage snapped to: exact, x * 256 is a whole number.
    const ax = tri[0] * 256,
      ay = tri[1] * 256,
      az = tri[2],
      aw = tri[3];
    let bx = tri[4] * 256,
      by = tri[5] * 256,
      bz = tri[6],
      bw = tri[7];
    let cx = tri[8] * 256,
      cy = tri[9] * 256,
      cz = tri[10],
      cw = tri[11];
    let area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area === 0) continue;
    if (area < 0) {
      // wind every triangle the same way: swap b and c
      [b, c] = [c, b];
      [bx, by, bz, bw, cx, cy, cz, cw] = [cx, cy, cz, cw, bx, by, bz, bw];
      area = -area;
    }
    // Bounding box of pixel centres (centre of pixel i is at 256 i + 128).
    const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8),
      maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
    const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8),
      maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
    // Top-left rule: a centre exactly on an edge belongs to the triangle only for a
    // top edge (horizontal, going right) or a left edge (going up).
    const bias = (x0, y0, x1, y1) => ((y0 === y1 && x1 > x0) || y1 < y0 ? 0 : -1);
    const b0 = bias(bx, by, cx, cy),
      b1 = bias(cx, cy, ax, ay),
      b2 = bias(ax, ay, bx, by);
    const f = frame.drawIds[t];
    const rgbFlat = flat ? frame.rgba(faceColors[3 * f], faceColors[3 * f + 1], faceColors[3 * f + 2]) : 0;
    const invArea = f32(1 / area);
    const dzb = (bz - az) / area,
      dzc = (cz - az) / area; // depth from corner a, in doubles
    for (let y = minY; y <= maxY; y++) {
      const py = 256 * y + 128;
      for (let x = minX; x <= maxX; x++) {
        const px = 256 * x + 128;
        const e0 = (cx - bx) * (py - by) - (cy - by) * (px - bx);
        const e1 = (ax - cx) * (py - cy) - (ay - cy) * (px - cx);
        const e2 = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
        if (e0 + b0 < 0 || e1 + b1 < 0 || e2 + b2 < 0) continue;
        const d = f32(az + (e1 * dzb + e2 * dzc));
        if (depth) {
          const i = y * width + x;
          if (!(d < depth[i])) continue;
          depth[i] = d;
        }
        if (flat) {
          frame.setPixel(x, y, rgbFlat);
          continue;
        }
        // Perspective-correct weights: interpolate attribute / w, divide by 1 / w.
        const l0 = f32(e0 * invArea),
          l1 = f32(e1 * invArea),
          l2 = f32(e2 * invArea);
        const w0 = l0 * aw,
          w1 = l1 * bw,
          w2 = l2 * cw,
          s = w0 + w1 + w2;
        const ka = w0 / s,
          kb = w1 / s,
          kc = w2 / s;
        frame.setPixel(
          x,
          y,
          frame.rgba(
            ka * colors[3 * a] + kb * colors[3 * b] + kc * colors[3 * c],
            ka * colors[3 * a + 1] + kb * colors[3 * b + 1] + kc * colors[3 * c + 1],
            ka * colors[3 * a + 2] + kb * colors[3 * b + 2] + kc * colors[3 * c + 2],
          ),
        );
      }
    }
  }
}

const f32 = Math.fround;
