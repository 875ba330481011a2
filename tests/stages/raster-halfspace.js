// A raster stage as a student writes it for the half-space lab: edge functions on
// the snapped 24.8 fixed-point vertices, the top-left rule, a z-buffer, flat or
// Gouraud colour. Direct array access throughout (the paper's Figure 5 style).
// @ts-check

/**
 * @param {import('../../web/src/engine/worker/stage-frame.js').StageFrame} frame
 * @returns {void}
 */
export default function raster(frame) {
  const { width, height, color, depth, screenXY: xy, screenZ: z, screenInvW: iw, drawTris, drawIds } = frame;
  const flat = frame.shading === 'flat';
  const faceColors = frame.faceColors,
    colors = frame.colors;

  for (let t = 0; t < frame.drawCount; t++) {
    let a = drawTris[3 * t],
      b = drawTris[3 * t + 1],
      c = drawTris[3 * t + 2];
    let ax = xy[2 * a],
      ay = xy[2 * a + 1],
      bx = xy[2 * b],
      by = xy[2 * b + 1],
      cx = xy[2 * c],
      cy = xy[2 * c + 1];
    let area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area === 0) continue;
    if (area < 0) {
      // wind every triangle the same way: swap b and c
      [b, c] = [c, b];
      [bx, by, cx, cy] = [cx, cy, bx, by];
      area = -area;
    }
    // Bounding box of pixel centres (centre of pixel i is at 256 i + 128).
    const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8),
      maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
    const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8),
      maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
    // Top-left rule: a centre exactly on an edge belongs to the triangle only for a
    // top edge (horizontal, going right) or a left edge (going up).
    /**
     * @param {number} x0
     * @param {number} y0
     * @param {number} x1
     * @param {number} y1
     */
    const bias = (x0, y0, x1, y1) => ((y0 === y1 && x1 > x0) || y1 < y0 ? 0 : -1);
    const b0 = bias(bx, by, cx, cy),
      b1 = bias(cx, cy, ax, ay),
      b2 = bias(ax, ay, bx, by);
    const f = drawIds[t];
    const rgbFlat = flat ? frame.rgba(faceColors[3 * f], faceColors[3 * f + 1], faceColors[3 * f + 2]) : 0;
    const invArea = f32(1 / area);
    // Depth from corner a, z = za + (E1 (zb - za) + E2 (zc - za)) / area, in doubles
    // from the exact E: every triangle of one plane then rounds it to the same float,
    // so coplanar triangles do not z-fight (the reference's formula, to the bit).
    const za = z[a],
      dzb = (z[b] - za) / area,
      dzc = (z[c] - za) / area;
    for (let y = minY; y <= maxY; y++) {
      const py = 256 * y + 128;
      for (let x = minX; x <= maxX; x++) {
        const px = 256 * x + 128;
        // Edge functions: exact in doubles, since |E| < 2^53 inside the guard band.
        const e0 = (cx - bx) * (py - by) - (cy - by) * (px - bx);
        const e1 = (ax - cx) * (py - cy) - (ay - cy) * (px - cx);
        const e2 = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
        if (e0 + b0 < 0 || e1 + b1 < 0 || e2 + b2 < 0) continue;
        const i = y * width + x;
        const d = f32(za + (e1 * dzb + e2 * dzc));
        if (depth) {
          if (!(d < depth[i])) continue;
          depth[i] = d;
        }
        if (flat) {
          color[i] = rgbFlat;
          continue;
        }
        // Perspective-correct weights: interpolate attribute / w, divide by 1 / w.
        const l0 = f32(e0 * invArea),
          l1 = f32(e1 * invArea),
          l2 = f32(e2 * invArea);
        const w0 = l0 * iw[a],
          w1 = l1 * iw[b],
          w2 = l2 * iw[c],
          s = w0 + w1 + w2;
        const ka = w0 / s,
          kb = w1 / s,
          kc = w2 / s;
        color[i] = frame.rgba(
          ka * colors[3 * a] + kb * colors[3 * b] + kc * colors[3 * c],
          ka * colors[3 * a + 1] + kb * colors[3 * b + 1] + kc * colors[3 * c + 1],
          ka * colors[3 * a + 2] + kb * colors[3 * b + 2] + kc * colors[3 * c + 2],
        );
      }
    }
  }
}

const f32 = Math.fround;
