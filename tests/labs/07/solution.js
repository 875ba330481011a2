// Lab 7, solved as a student would: the depth from the corners'
// window depths by the edge functions, a strict test, then the write.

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
  // z = za + (E1 (zb - za) + E2 (zc - za)) / area: affine on the screen.
  const za = frame.screenZ[a];
  const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;

  for (let y = minY; y <= maxY; y++) {
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128, py = 256 * y + 128;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const p = y * width + x;
      if (depth) {
        const z = f32(za + (e1 * dzb + e2 * dzc));
        if (!(z < depth[p])) continue; // a tie stays with the one drawn first
        depth[p] = z;
      }
      color[p] = colour;
    }
  }
}
