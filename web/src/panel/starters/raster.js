// The raster stage (A6, A7): triangles to pixels by the half-space
// method. A pixel is covered when its centre is on the inner side
// of all three edges; the top-left rule decides centres exactly on
// an edge; a z-buffer keeps the nearest. Colour is flat (one per
// face) or Gouraud (blended from the corners).
//
// Precision: the screen stage snapped every vertex to 1/256 pixel
// (24.8 fixed point) and pixel centres sit at 128/256 past each
// whole pixel, so every edge function below is an exact integer.
// Deciding coverage involves no rounding.

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

// The edge function of the directed edge a -> b at point p: twice
// the signed area of the triangle (a, b, p). Zero on the edge's
// line, positive on one side, negative on the other. Exact in
// doubles: in the guard band |E| < 2^47.
function edge(ax, ay, bx, by, px, py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// The top-left rule. A centre exactly on an edge (E = 0) belongs to
// the triangle only if the edge is a top edge (horizontal, running
// right: y points down) or a left edge (running up). Two triangles
// that share an edge run it in opposite directions, so exactly one
// of them takes each pixel along it. As a bias: the pixel is
// covered when E + bias >= 0.
function bias(ax, ay, bx, by) {
  const top = ay === by && bx > ax;
  const left = by < ay;
  return top || left ? 0 : -1;
}

const f32 = Math.fround; // rounds to float, as the reference does
const WHITE = 0xffffffff;

function drawTriangle(frame, i) {
  const { screenXY: xy, drawTris, width, height, color, depth } = frame;
  let a = drawTris[3 * i], b = drawTris[3 * i + 1], c = drawTris[3 * i + 2];
  let ax = xy[2 * a], ay = xy[2 * a + 1];
  let bx = xy[2 * b], by = xy[2 * b + 1];
  let cx = xy[2 * c], cy = xy[2 * c + 1];
  let area = edge(ax, ay, bx, by, cx, cy);
  if (area === 0) return; // a line or a point covers no pixel centre
  if (area < 0) {
    // Wind every triangle the same way round (swap b and c): inside
    // is then E > 0 for all three edges.
    let t = b; b = c; c = t;
    t = bx; bx = cx; cx = t;
    t = by; by = cy; cy = t;
    area = -area;
  }

  // The pixel centres in the triangle's box, within the
  // framebuffer. The first centre at or after subpixel s is (s +
  // 127) >> 8, the last at or before it is (s - 128) >> 8.
  const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8);
  const maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
  const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8);
  const maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
  if (minX > maxX || minY > maxY) return;

  // Edge k is the one opposite corner k: E0 for b -> c, E1 for c ->
  // a, E2 for a -> b.
  const bias0 = bias(bx, by, cx, cy);
  const bias1 = bias(cx, cy, ax, ay);
  const bias2 = bias(ax, ay, bx, by);
  // E at the box's first centre, and its change one pixel right and
  // one down. E is linear in p, so a step adds a constant, exactly,
  // however far we go.
  const px = 256 * minX + 128, py = 256 * minY + 128;
  let row0 = edge(bx, by, cx, cy, px, py);
  let row1 = edge(cx, cy, ax, ay, px, py);
  let row2 = edge(ax, ay, bx, by, px, py);
  const right0 = -256 * (cy - by), down0 = 256 * (cx - bx);
  const right1 = -256 * (ay - cy), down1 = 256 * (ax - cx);
  const right2 = -256 * (by - ay), down2 = 256 * (bx - ax);

  // Flat: the face's colour, lit by the view stage. Gouraud: the
  // corners' lit colours, blended.
  const flat = frame.shading === 'flat';
  const faceColor = flat ? faceRGBA(frame, frame.drawIds[i]) : 0;
  const k = frame.colors;
  const invArea = f32(1 / area);
  // Depth is affine on the screen. From corner a, with E1 and E2
  // the edge functions that weigh b and c:
  //   z = za + (E1 (zb - za) + E2 (zc - za)) / area.
  // Two triangles on one plane must give a shared pixel the very
  // same depth, or the one drawn second wins wherever its rounding
  // comes out lower (z-fighting). In doubles, from the exact E, the
  // sum is far finer than a float's step, so every triangle of the
  // plane rounds it to the same float; a constant depth is za
  // exactly. The reference computes it so, to the bit.
  const za = frame.screenZ[a];
  const dzb = (frame.screenZ[b] - za) / area;
  const dzc = (frame.screenZ[c] - za) / area;
  const wa = frame.screenInvW[a], wb = frame.screenInvW[b];
  const wc = frame.screenInvW[c];

  for (let y = minY; y <= maxY; y++) {
    let e0 = row0, e1 = row1, e2 = row2;
    for (let x = minX; x <= maxX; x++) {
      if (e0 + bias0 >= 0 && e1 + bias1 >= 0 && e2 + bias2 >= 0) {
        const p = y * width + x;
        const z = f32(za + (e1 * dzb + e2 * dzc));
        // Strictly nearer: on a tie the triangle drawn first keeps
        // the pixel.
        if (!depth || z < depth[p]) {
          if (depth) depth[p] = z;
          if (flat) {
            color[p] = faceColor;
          } else if (k.length === 0) {
            color[p] = WHITE; // nothing was lit per vertex
          } else {
            // Barycentrics: each E over the area; they sum to 1
            // and weigh a, b, c. Then the perspective-correct
            // weights: blend attribute/w and 1/w, divide.
            const l0 = f32(f32(e0) * invArea);
            const l1 = f32(f32(e1) * invArea);
            const l2 = f32(f32(e2) * invArea);
            const q0 = l0 * wa, q1 = l1 * wb, q2 = l2 * wc;
            const s = q0 + q1 + q2;
            const ka = q0 / s, kb = q1 / s, kc = q2 / s;
            color[p] = frame.rgba(
              ka * k[3 * a] + kb * k[3 * b] + kc * k[3 * c],
              ka * k[3 * a + 1] + kb * k[3 * b + 1] + kc * k[3 * c + 1],
              ka * k[3 * a + 2] + kb * k[3 * b + 2] + kc * k[3 * c + 2],
            );
          }
        }
      }
      e0 += right0;
      e1 += right1;
      e2 += right2;
    }
    row0 += down0;
    row1 += down1;
    row2 += down2;
  }
}

function faceRGBA(frame, face) {
  const f = frame.faceColors;
  return frame.rgba(f[3 * face], f[3 * face + 1], f[3 * face + 2]);
}
