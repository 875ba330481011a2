// Lab 7: Z-buffer. The raster stage with a depth test, so that the
// nearest surface wins at every pixel whatever the drawing order.
//
// The rasterizer is given: the half-space method, which finds a
// pixel inside a triangle when its centre is on the inner side of
// all three edges (edge functions, exact in integers; the top-left
// rule for centres on an edge). Yours to write: the depth at each
// covered pixel, the test, and keeping the nearest.
//
// frame.depth holds one window depth per pixel, 0 at the near
// plane and 1 at the far plane, cleared to 1 before every frame;
// frame.screenZ holds each screen vertex's window depth.

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

// The edge function of a -> b at p: twice the signed area of (a, b, p).
function edge(ax, ay, bx, by, px, py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// A centre exactly on an edge belongs to the triangle only when the
// edge is a top edge or a left edge.
function bias(ax, ay, bx, by) {
  return (ay === by && bx > ax) || by < ay ? 0 : -1;
}

const f32 = Math.fround;

function drawTriangle(frame, i) {
  const { screenXY: xy, drawTris, width, height, color, depth } = frame;
  let a = drawTris[3 * i], b = drawTris[3 * i + 1], c = drawTris[3 * i + 2];
  let ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1], cx = xy[2 * c], cy = xy[2 * c + 1];
  let area = edge(ax, ay, bx, by, cx, cy);
  if (area === 0) return;
  if (area < 0) {
    // Wind it the other way round (swap b and c): inside is E > 0.
    [b, c, bx, cx, by, cy] = [c, b, cx, bx, cy, by];
    area = -area;
  }
  // The centres in the triangle's box (screenXY is in 1/256 pixel).
  const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8), maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
  const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8), maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
  const bias0 = bias(bx, by, cx, cy), bias1 = bias(cx, cy, ax, ay), bias2 = bias(ax, ay, bx, by);
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  const colour = frame.rgba(f[id], f[id + 1], f[id + 2]);
  // TODO: what depth needs once per triangle (the corners' screenZ).

  for (let y = minY; y <= maxY; y++) {
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128, py = 256 * y + 128;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const p = y * width + x;
      // TODO: the depth at this centre; draw only when it is nearer
      // than what depth[p] holds, and keep it there. (Without a
      // z-buffer, frame.depth is null: then draw every pixel.)
      color[p] = colour;
    }
  }
}
