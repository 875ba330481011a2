// Lab 10: Phong shading. The raster stage lights every pixel: the
// view-space position and normal blended from the corners,
// perspective-correctly, the normal made unit again, and the Phong
// model there.
//
// Coverage and the depth test are given (Labs 6 and 7): drawTriangle
// calls setUp once per triangle and shadePixel for every pixel it
// draws, with the screen's barycentrics l0, l1, l2 of corners a, b, c
// (they sum to 1). frame.positions and frame.normals are in view
// space, the eye at the origin; frame.screenInvW holds each corner's
// 1 / w.
import { dot, normalize, subtract } from './helpers.js';

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

// ---- given: coverage and depth (Labs 6 and 7) --------------------------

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
const rgb = [0, 0, 0];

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
  const za = frame.screenZ[a], dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;
  const invArea = f32(1 / area);
  setUp(frame, a, b, c);

  for (let y = minY; y <= maxY; y++) {
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128, py = 256 * y + 128;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const p = y * width + x;
      const z = f32(za + (e1 * dzb + e2 * dzc));
      if (depth && !(z < depth[p])) continue;
      if (depth) depth[p] = z;
      // The screen's barycentrics: each E over twice the area.
      shadePixel(frame, f32(e0) * invArea, f32(e1) * invArea, f32(e2) * invArea, rgb);
      color[p] = frame.rgba(rgb[0], rgb[1], rgb[2]);
    }
  }
}

// ---- yours ----------------------------------------------------------

// The triangle's corners: view-space positions and normals, and 1/w.
const P = [[0, 0, 0], [0, 0, 0], [0, 0, 0]], N = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
const invW = [0, 0, 0];

function setUp(frame, a, b, c) {
  // TODO: corners a, b, c's positions and normals into P and N, their
  // 1 / w into invW.
}

const point = [0, 0, 0], normal = [0, 0, 0];

/** The colour at the pixel whose screen barycentrics are l0, l1, l2, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  // TODO: the perspective-correct weights; the point and the normal
  // they blend; the normal made unit again; then shade().
  shade(out, point, normal, frame.material, frame.lights);
}

const toEye = [0, 0, 0], toLight = [0, 0, 0], mirror = [0, 0, 0];

/** The Phong model at point p with unit normal n (view space), r g b into out. */
function shade(out, p, n, material, lights) {
  const { albedo, ambient, diffuse, specular, shininess } = material;
  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k];
  for (const light of lights) {
    // TODO: L towards the light, the diffuse term, R and the specular
    // term, times light.color (as in Lab 8, now at every pixel).
  }
  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
}
