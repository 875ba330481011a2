// Lab 13, solved as a student would: the slow starter's arithmetic kept
// to the last rounding, its allocation and calls moved out of the pixel
// loop: the corners read once per triangle into locals, the edge
// functions stepped by their constant differences along a row, the
// colour worked out once, the pixel written straight into frame.color.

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
    [b, c, bx, cx, by, cy] = [c, b, cx, bx, cy, by];
    area = -area;
  }
  const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8), maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
  const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8), maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
  const bias0 = bias(bx, by, cx, cy), bias1 = bias(cx, cy, ax, ay), bias2 = bias(ax, ay, bx, by);
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  const colour = frame.rgba(f[id], f[id + 1], f[id + 2]);
  const za = frame.screenZ[a];
  const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;
  // One pixel to the right adds -(dy of the edge) * 256 to its edge function:
  // integers all the way, so stepping gives exactly what edge() would.
  const step0 = -(cy - by) * 256, step1 = -(ay - cy) * 256, step2 = -(by - ay) * 256;

  for (let y = minY; y <= maxY; y++) {
    const px = 256 * minX + 128, py = 256 * y + 128;
    let e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
    for (let x = minX, p = y * width + minX; x <= maxX; x++, p++, e0 += step0, e1 += step1, e2 += step2) {
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const z = f32(za + (e1 * dzb + e2 * dzc));
      if (!(z < depth[p])) continue;
      depth[p] = z;
      color[p] = colour;
    }
  }
}
