// Lab 14: Robustness. A half-space rasterizer that draws the right
// picture almost everywhere, and that is the trouble: it works on
// float pixels, its test keeps every centre that lies on an edge, and
// the hard cases of the checks find where it goes wrong. Make it
// exact (the instructions say how and why):
//
//   1. corners from frame.screenXY, the screen stage's 24.8 fixed
//      point (pixels times 256, whole numbers), centres at 256 x + 128;
//   2. edge functions in whole numbers, exact in JavaScript's doubles
//      (and never through a 32-bit operator: |, >>, Math.imul);
//   3. the top-left rule for centres exactly on an edge;
//   4. the box of centres clamped to the framebuffer.
//
// The depth test and the colour are given: they are Lab 7's.

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

const f32 = Math.fround;
const corner = new Float32Array(12); // x, y (pixels), window z, 1/w of each corner

// The edge function of a -> b at p, A px + B py + C, in float: twice the
// signed area of the triangle (a, b, p).
// TODO: exact, on the fixed-point corners.
function edge(ax, ay, bx, by, px, py) {
  return f32(f32(f32(f32(ay - by) * px) + f32(f32(bx - ax) * py)) + f32(f32(ax * by) - f32(ay * bx)));
}

function drawTriangle(frame, i) {
  const { width, height, color, depth } = frame;
  // TODO: the corners from frame.screenXY (vertex v at 2 v, 2 v + 1)
  // and frame.screenZ, for the vertices frame.drawTris[3 i ... 3 i + 2].
  frame.getScreenTriangle(i, corner);
  let ax = corner[0], ay = corner[1], za = corner[2];
  let bx = corner[4], by = corner[5], zb = corner[6];
  let cx = corner[8], cy = corner[9], zc = corner[10];
  let area = edge(ax, ay, bx, by, cx, cy);
  if (area === 0) return;
  if (area < 0) {
    // Wind it the other way round (swap b and c): inside is E > 0.
    [bx, cx, by, cy, zb, zc] = [cx, bx, cy, by, zc, zb];
    area = -area;
  }
  // The pixels whose centres may be inside: the corners' box, a pixel
  // too wide, within the framebuffer.
  // TODO: in fixed point, exactly the first and last centres inside it.
  const minX = Math.max(0, Math.floor(Math.min(ax, bx, cx))), maxX = Math.min(width - 1, Math.floor(Math.max(ax, bx, cx)));
  const minY = Math.max(0, Math.floor(Math.min(ay, by, cy))), maxY = Math.min(height - 1, Math.floor(Math.max(ay, by, cy)));
  // TODO: the top-left rule, one bias per edge.
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  const colour = frame.rgba(f[id], f[id + 1], f[id + 2]);
  // Depth from corner a: z = za + (E1 (zb - za) + E2 (zc - za)) / area.
  const dzb = (zb - za) / area, dzc = (zc - za) / area;

  for (let y = minY; y <= maxY; y++) {
    const py = y + 0.5;
    for (let x = minX; x <= maxX; x++) {
      const px = x + 0.5;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
      if (e0 < 0 || e1 < 0 || e2 < 0) continue;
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
