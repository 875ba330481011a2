// coverage.js: the raster loop of Labs 6 and 7, given to Labs 10, 11 and 12.
// Your stage imports it and writes only what the lab teaches:
//
//   import { drawTriangles } from './coverage.js';
//   export default function raster(frame) {
//     drawTriangles(frame, setUp, shadePixel);
//   }
//
// For every triangle the screen stage handed on, drawTriangles calls
// setUp(frame, a, b, c) once, with the numbers of its three screen vertices,
// then shadePixel(frame, l0, l1, l2, out) for every pixel centre it covers
// that passes the depth test. l0, l1, l2 are the centre's barycentrics on the
// screen, the weights of corners a, b and c (each edge function over twice
// the area; they sum to 1). shadePixel puts the pixel's r, g, b (0 to 1) in
// out, and drawTriangles writes them to the framebuffer.
//
// Read only: this tab is the lab's, and the checks run this text.

/** Draws the frame's triangles, shading each covered pixel with shadePixel. */
export function drawTriangles(frame, setUp, shadePixel) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i, setUp, shadePixel);
}

// The edge function of a -> b at p: twice the signed area of (a, b, p).
// Coordinates are whole 1/256 pixels, so it is exact.
function edge(ax, ay, bx, by, px, py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// The top-left rule: a centre exactly on an edge belongs to the triangle only
// when the edge is a top edge (level, running right) or a left edge (running
// up), so two triangles that share an edge cover each pixel on it once.
function bias(ax, ay, bx, by) {
  return (ay === by && bx > ax) || by < ay ? 0 : -1;
}

const f32 = Math.fround;
const rgb = [0, 0, 0]; // what shadePixel puts in out, made once

function drawTriangle(frame, i, setUp, shadePixel) {
  const { screenXY: xy, drawTris, width, height, color, depth } = frame;
  const a = drawTris[3 * i];
  const first = drawTris[3 * i + 1];
  const second = drawTris[3 * i + 2];
  const wound = edge(xy[2 * a], xy[2 * a + 1], xy[2 * first], xy[2 * first + 1], xy[2 * second], xy[2 * second + 1]);
  if (wound === 0) return; // a line or a point covers no centre
  // Inside is E > 0: a triangle wound the other way round is drawn as a, c, b.
  const b = wound > 0 ? first : second;
  const c = wound > 0 ? second : first;
  const area = Math.abs(wound);
  const ax = xy[2 * a];
  const ay = xy[2 * a + 1];
  const bx = xy[2 * b];
  const by = xy[2 * b + 1];
  const cx = xy[2 * c];
  const cy = xy[2 * c + 1];
  // The centres in the triangle's box (screenXY is in 1/256 pixel, centres at
  // 256 x + 128), cut to the framebuffer.
  const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8);
  const maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
  const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8);
  const maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
  const bias0 = bias(bx, by, cx, cy);
  const bias1 = bias(cx, cy, ax, ay);
  const bias2 = bias(ax, ay, bx, by);
  // Window depth is affine on the screen: za, and steps along E1 and E2.
  const za = frame.screenZ[a];
  const dzb = (frame.screenZ[b] - za) / area;
  const dzc = (frame.screenZ[c] - za) / area;
  // The barycentrics in float, as the reference computes them.
  const invArea = f32(1 / area);
  setUp(frame, a, b, c);

  for (let y = minY; y <= maxY; y++) {
    const py = 256 * y + 128;
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py);
      const e1 = edge(cx, cy, ax, ay, px, py);
      const e2 = edge(ax, ay, bx, by, px, py);
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const p = y * width + x;
      // The depth test (Lab 7): the nearest wins, ties to the first drawn.
      const z = f32(za + (e1 * dzb + e2 * dzc));
      if (depth && !(z < depth[p])) continue;
      if (depth) depth[p] = z;
      shadePixel(frame, f32(e0) * invArea, f32(e1) * invArea, f32(e2) * invArea, rgb);
      color[p] = frame.rgba(rgb[0], rgb[1], rgb[2]);
    }
  }
}
