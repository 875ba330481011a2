// The screen stage (A5, A9): projection to clip space, clipping,
// the perspective divide, the viewport, and snapping to 1/256
// pixel.
//
// Clipping happens in clip space, before the divide, where it is
// linear: a vertex made on a clip plane takes every attribute by
// the same blend as its position. The near plane matters most: a
// vertex at or behind the eye has w <= 0 and must never be divided
// by it. The side planes are pushed out to a guard band far outside
// the screen: a triangle that only pokes over an edge of the screen
// is not cut (the raster stage skips the pixels outside), and the
// band keeps screen coordinates small enough for the raster stage's
// fixed point.
import { transformPoint4 } from './helpers.js';

// The contract: |x|, |y| stay below 2^14 pixels.
const GUARD_BAND_PIXELS = 1 << 14;
// Plane numbers: 0 near, 1 far, then 2 to 5 left, right, bottom,
// top.
const NEAR = 0, FAR = 1;

// Kept from frame to frame, grown when a frame needs more.
let clip = new Float32Array(0); // x y z w of every vertex, clip space
// Per vertex, the planes it is outside of: bits 0-5 for the screen's
// own volume, bits 8-13 for the guard band's.
let codes = new Uint16Array(0);
let tris = new Uint32Array(0); // triangles to draw, 3 vertex numbers each
let ids = new Uint32Array(0); // the list triangle each one came from
// Each new vertex: on the edge from a to b, at t (0 at a, 1 at b).
let madeFrom = new Uint32Array(0), madeT = new Float32Array(0);
let made = 0, drawn = 0, vertexCount = 0;

const q = [0, 0, 0, 0];
// A triangle gains at most one corner per plane: 3 + 6.
const polygon = new Uint32Array(9), cut = new Uint32Array(9);

export default function screen(frame) {
  vertexCount = frame.vertexCount;
  made = 0;
  drawn = 0;
  const guard = GUARD_BAND_PIXELS / Math.max(frame.width, frame.height);
  project(frame, guard);
  for (const t of frame.visible) clipTriangle(frame, t, guard);

  // The new vertices join every vertex stream, blended like their
  // positions.
  if (made > 0) {
    const first = frame.addVertices(made); // this moves the arrays
    blendNewVertices(frame.positions, 3, first);
    blendNewVertices(frame.normals, 3, first);
    blendNewVertices(frame.colors, 3, first);
    blendNewVertices(frame.uvs, 2, first);
    blendNewVertices(frame.tangents, 3, first);
  }
  frame.setDrawCount(drawn);
  frame.drawTris.set(tris.subarray(0, 3 * drawn));
  frame.drawIds.set(ids.subarray(0, drawn));
  toScreen(frame);
}

function project(frame, guard) {
  const P = frame.projMatrix, p = frame.positions;
  clip = grow(clip, 4 * vertexCount);
  codes = grow(codes, vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    transformPoint4(q, P, p[3 * v], p[3 * v + 1], p[3 * v + 2]);
    clip.set(q, 4 * v);
    codes[v] = outside(v, 1) | (outside(v, guard) << 8);
  }
}

// How far clip vertex v is inside a plane of the view volume
// (negative: outside). The volume is -w <= x, y, z <= w; g pushes
// the side planes out.
function inside(v, plane, g) {
  const x = clip[4 * v], y = clip[4 * v + 1];
  const z = clip[4 * v + 2], w = clip[4 * v + 3];
  switch (plane) {
    case NEAR: return z + w;
    case FAR: return w - z;
    case 2: return x + g * w;
    case 3: return g * w - x;
    case 4: return y + g * w;
    default: return g * w - y;
  }
}

/** One bit for each plane that vertex v is outside of. */
function outside(v, guard) {
  let bits = 0;
  for (let plane = 0; plane < 6; plane++) {
    const g = plane <= FAR ? 1 : guard;
    if (inside(v, plane, g) < 0) bits |= 1 << plane;
  }
  return bits;
}

function clipTriangle(frame, t, guard) {
  const idx = frame.indices;
  const a = idx[3 * t], b = idx[3 * t + 1], c = idx[3 * t + 2];
  const ca = codes[a], cb = codes[b], cc = codes[c];
  // Wholly outside one plane of the screen's own volume: none of it
  // can show.
  if (ca & cb & cc & 0x3f) return;
  // The planes of the guard band it crosses.
  const crossing = (ca | cb | cc) >> 8;
  if (crossing === 0) return emit(a, b, c, t);

  // Sutherland-Hodgman: cut the polygon by each plane it crosses,
  // keeping the part inside.
  polygon[0] = a;
  polygon[1] = b;
  polygon[2] = c;
  let n = 3;
  for (let plane = 0; plane < 6 && n > 0; plane++) {
    if (!(crossing & (1 << plane))) continue;
    const g = plane <= FAR ? 1 : guard;
    let m = 0;
    for (let i = 0; i < n; i++) {
      const from = polygon[i], to = polygon[(i + 1) % n];
      const dFrom = inside(from, plane, g), dTo = inside(to, plane, g);
      if (dFrom >= 0) cut[m++] = from;
      if ((dFrom >= 0) !== (dTo >= 0)) {
        cut[m++] = newVertex(from, to, dFrom / (dFrom - dTo));
      }
    }
    for (let i = 0; i < m; i++) polygon[i] = cut[i];
    n = m;
  }
  // What is left is convex: draw it as a fan of triangles from its
  // first corner.
  for (let i = 1; i + 1 < n; i++) {
    emit(polygon[0], polygon[i], polygon[i + 1], t);
  }
}

/** A vertex on the edge from a to b, at t; returns its number. */
function newVertex(a, b, t) {
  const v = vertexCount + made;
  clip = grow(clip, 4 * (v + 1));
  for (let k = 0; k < 4; k++) {
    const from = clip[4 * a + k], to = clip[4 * b + k];
    clip[4 * v + k] = from + t * (to - from);
  }
  madeFrom = grow(madeFrom, 2 * (made + 1));
  madeT = grow(madeT, made + 1);
  madeFrom[2 * made] = a;
  madeFrom[2 * made + 1] = b;
  madeT[made] = t;
  made++;
  return v;
}

function emit(a, b, c, t) {
  tris = grow(tris, 3 * (drawn + 1));
  ids = grow(ids, drawn + 1);
  tris[3 * drawn] = a;
  tris[3 * drawn + 1] = b;
  tris[3 * drawn + 2] = c;
  ids[drawn++] = t;
}

// New vertices are made in order, each from older ones, so one pass
// in order has every new vertex's inputs ready when it is needed.
function blendNewVertices(s, width, first) {
  if (s.length === 0) return; // a stream this frame does not carry
  for (let k = 0; k < made; k++) {
    const a = width * madeFrom[2 * k], b = width * madeFrom[2 * k + 1];
    const t = madeT[k], v = width * (first + k);
    for (let j = 0; j < width; j++) {
      s[v + j] = s[a + j] + t * (s[b + j] - s[a + j]);
    }
  }
}

// The perspective divide and the viewport: clip space to pixels, y
// down, snapped to 1/256 pixel (24.8 fixed point) as GPUs do.
function toScreen(frame) {
  const { screenXY, screenZ, screenInvW, width, height } = frame;
  for (let v = 0; v < frame.vertexCount; v++) {
    const w = clip[4 * v + 3];
    if (!(w > 0)) {
      // At or behind the eye: clipping made sure no drawn triangle
      // uses it.
      screenXY[2 * v] = screenXY[2 * v + 1] = 0;
      screenZ[v] = screenInvW[v] = 0;
      continue;
    }
    const x = (clip[4 * v] / w * 0.5 + 0.5) * width;
    const y = (0.5 - clip[4 * v + 1] / w * 0.5) * height; // row 0: the top
    screenXY[2 * v] = Math.round(x * 256);
    screenXY[2 * v + 1] = Math.round(y * 256);
    // Window depth, 0..1. A vertex clipping put on the near or far
    // plane can be a rounding error outside; the z-buffer wants it
    // inside.
    const z = clip[4 * v + 2] / w * 0.5 + 0.5;
    screenZ[v] = Math.min(Math.max(z, 0), 1);
    screenInvW[v] = 1 / w;
  }
}

/** `array` if it holds n, else a larger one of its kind with its contents. */
function grow(array, n) {
  if (array.length >= n) return array;
  const bigger = new array.constructor(Math.max(n, 2 * array.length, 64));
  bigger.set(array);
  return bigger;
}
