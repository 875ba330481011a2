// Lab 10: Phong shading. The raster stage lights every pixel: the
// view-space position and normal blended from the corners,
// perspective-correctly, the normal made unit again, and the Phong
// model there. Coverage and the depth test are given.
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
  corner(frame, 0, a);
  corner(frame, 1, b);
  corner(frame, 2, c);
}

function corner(frame, k, v) {
  for (let j = 0; j < 3; j++) {
    P[k][j] = frame.positions[3 * v + j];
    N[k][j] = frame.normals[3 * v + j];
  }
  invW[k] = frame.screenInvW[v];
}

const point = [0, 0, 0], normal = [0, 0, 0];

/** The colour at the pixel whose screen barycentrics are l0, l1, l2, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  // Perspective-correct: blend attribute / w and 1 / w, then divide.
  const q0 = l0 * invW[0], q1 = l1 * invW[1], q2 = l2 * invW[2];
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;
  for (let j = 0; j < 3; j++) {
    point[j] = k0 * P[0][j] + k1 * P[1][j] + k2 * P[2][j];
    normal[j] = k0 * N[0][j] + k1 * N[1][j] + k2 * N[2][j];
  }
  // A blend of unit normals is shorter than 1 between the corners.
  normalize(normal, normal);
  shade(out, point, normal, frame.material, frame.lights);
}

const toEye = [0, 0, 0], toLight = [0, 0, 0], mirror = [0, 0, 0];

/** The Phong model at point p with unit normal n, into out. */
function shade(out, p, n, material, lights) {
  const { albedo, ambient, diffuse, specular, shininess } = material;
  for (let k = 0; k < 3; k++) toEye[k] = -p[k];
  normalize(toEye, toEye);
  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k];
  for (const light of lights) {
    const L = light.vector;
    if (light.kind === 'directional') {
      toLight[0] = L[0];
      toLight[1] = L[1];
      toLight[2] = L[2];
    } else {
      normalize(toLight, subtract(toLight, L, p));
    }
    const nl = dot(n, toLight);
    if (nl <= 0) continue;
    for (let k = 0; k < 3; k++) mirror[k] = 2 * nl * n[k] - toLight[k];
    const rv = Math.max(dot(mirror, toEye), 0);
    const highlight = specular * Math.pow(rv, shininess);
    for (let k = 0; k < 3; k++) out[k] += (diffuse * nl * albedo[k] + highlight) * light.color[k];
  }
  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
}
