// Lab 14, solved as a student would: edge functions in whole numbers on
// the 24.8 corners of screenXY, the top-left rule for centres on an
// edge, the box of centres clamped to the framebuffer.

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

// Twice the signed area of (a, b, p) in 1/256 pixel. The corners are
// whole numbers below 2^22 inside the guard band, so each product is
// below 2^46 and a double holds it exactly; no 32-bit operator here.
function edge(ax, ay, bx, by, px, py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// Top-left rule: a centre exactly on an edge belongs to the triangle
// only when the edge is a top edge (level, going right) or a left edge
// (going up). E + bias >= 0 is then the whole test: E is a whole number.
function bias(ax, ay, bx, by) {
  return (ay === by && bx > ax) || by < ay ? 0 : -1;
}

// The first pixel whose centre (256 i + 128) is at or after v, and the
// last at or before it.
const firstCentre = (v) => (v + 127) >> 8;
const lastCentre = (v) => (v - 128) >> 8;

const f32 = Math.fround;

function drawTriangle(frame, i) {
  const { screenXY: xy, screenZ, drawTris, width, height, color, depth } = frame;
  let a = drawTris[3 * i], b = drawTris[3 * i + 1], c = drawTris[3 * i + 2];
  let ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1], cx = xy[2 * c], cy = xy[2 * c + 1];
  let area = edge(ax, ay, bx, by, cx, cy);
  if (area === 0) return;
  if (area < 0) {
    [b, c, bx, cx, by, cy] = [c, b, cx, bx, cy, by];
    area = -area;
  }
  const minX = Math.max(0, firstCentre(Math.min(ax, bx, cx))), maxX = Math.min(width - 1, lastCentre(Math.max(ax, bx, cx)));
  const minY = Math.max(0, firstCentre(Math.min(ay, by, cy))), maxY = Math.min(height - 1, lastCentre(Math.max(ay, by, cy)));
  const bias0 = bias(bx, by, cx, cy), bias1 = bias(cx, cy, ax, ay), bias2 = bias(ax, ay, bx, by);
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  const colour = frame.rgba(f[id], f[id + 1], f[id + 2]);
  const za = screenZ[a], dzb = (screenZ[b] - za) / area, dzc = (screenZ[c] - za) / area;

  for (let y = minY; y <= maxY; y++) {
    const py = 256 * y + 128;
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128;
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const p = y * width + x;
      if (depth) {
        const z = f32(za + (e1 * dzb + e2 * dzc));
        if (!(z < depth[p])) continue;
        depth[p] = z;
      }
      color[p] = colour;
    }
  }
}
