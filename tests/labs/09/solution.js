// Lab 9: Clipping. The screen stage: projection (given), then
// Cohen-Sutherland outcodes for every vertex, whole triangles
// rejected or kept by them, and the rest cut by Sutherland-Hodgman
// against each plane they cross; the divide and the viewport (given).
import { transformPoint4 } from './helpers.js';

// The contract: |x|, |y| stay below 2^14 pixels on screen.
const GUARD_BAND_PIXELS = 1 << 14;
// The planes of the view volume, each an outcode bit: 1 << plane.
const NEAR = 0, FAR = 1, LEFT = 2, RIGHT = 3, BOTTOM = 4, TOP = 5;

export default function screen(frame) {
  vertexCount = frame.vertexCount;
  made = 0;
  drawn = 0;
  const guard = GUARD_BAND_PIXELS / Math.max(frame.width, frame.height);
  project(frame);
  for (const t of frame.visible) clipTriangle(frame, t, guard);
  addNewVertices(frame);
  frame.setDrawCount(drawn);
  frame.drawTris.set(tris.subarray(0, 3 * drawn));
  frame.drawIds.set(ids.subarray(0, drawn));
  toScreen(frame);
}

// ---- given: clip space, new vertices, the screen ---------------------

// Kept from frame to frame, grown when a frame needs more.
let clip = new Float64Array(0); // x y z w of every vertex, clip space
let tris = new Uint32Array(0); // triangles to draw, 3 vertex numbers each
let ids = new Uint32Array(0); // the list triangle each one came from
// Each new vertex: on the edge from a to b, at t (0 at a, 1 at b).
let madeFrom = new Uint32Array(0), madeT = new Float64Array(0);
let made = 0, drawn = 0, vertexCount = 0;
const q = [0, 0, 0, 0];

/** Clip space, in doubles: a vertex far off screen keeps its precision. */
function project(frame) {
  const P = frame.projMatrix, p = frame.positions;
  clip = grow(clip, 4 * vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    transformPoint4(q, P, p[3 * v], p[3 * v + 1], p[3 * v + 2]);
    clip.set(q, 4 * v);
  }
}

/** Triangle (a, b, c), from list triangle t, to be drawn. */
function emit(a, b, c, t) {
  tris = grow(tris, 3 * (drawn + 1));
  ids = grow(ids, drawn + 1);
  tris[3 * drawn] = a;
  tris[3 * drawn + 1] = b;
  tris[3 * drawn + 2] = c;
  ids[drawn++] = t;
}

/** Records a new vertex on the edge from a to b at t, for every stream; its number. */
function record(a, b, t) {
  madeFrom = grow(madeFrom, 2 * (made + 1));
  madeT = grow(madeT, made + 1);
  madeFrom[2 * made] = a;
  madeFrom[2 * made + 1] = b;
  madeT[made] = t;
  return vertexCount + made++;
}

// The new vertices join every vertex stream, each blended from its
// edge's ends by its t. They are made in order, each from older ones,
// so one pass in order finds every input ready.
function addNewVertices(frame) {
  if (made === 0) return;
  const first = frame.addVertices(made); // this moves the arrays
  for (const [s, width] of [[frame.positions, 3], [frame.normals, 3], [frame.colors, 3], [frame.uvs, 2], [frame.tangents, 3]]) {
    for (let k = 0; s.length > 0 && k < made; k++) {
      const a = width * madeFrom[2 * k], b = width * madeFrom[2 * k + 1], v = width * (first + k);
      for (let j = 0; j < width; j++) s[v + j] = s[a + j] + madeT[k] * (s[b + j] - s[a + j]);
    }
  }
}

// The perspective divide and the viewport: clip space to pixels, y
// down, snapped to 1/256 pixel.
function toScreen(frame) {
  const { screenXY, screenZ, screenInvW, width, height } = frame;
  for (let v = 0; v < frame.vertexCount; v++) {
    const w = clip[4 * v + 3];
    if (!(w > 0)) {
      // At or behind the eye: no drawn triangle may use it.
      screenXY[2 * v] = screenXY[2 * v + 1] = 0;
      screenZ[v] = screenInvW[v] = 0;
      continue;
    }
    screenXY[2 * v] = Math.round((clip[4 * v] / w * 0.5 + 0.5) * width * 256);
    screenXY[2 * v + 1] = Math.round((0.5 - clip[4 * v + 1] / w * 0.5) * height * 256);
    screenZ[v] = Math.min(Math.max(clip[4 * v + 2] / w * 0.5 + 0.5, 0), 1);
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

// ---- yours ----------------------------------------------------------

// How far inside a plane clip vertex v is (negative: outside). The
// volume is -w <= x, y, z <= w; g pushes the side planes out to the
// guard band.
function inside(v, plane, g) {
  const x = clip[4 * v], y = clip[4 * v + 1], z = clip[4 * v + 2], w = clip[4 * v + 3];
  switch (plane) {
    case NEAR: return z + w;
    case FAR: return w - z;
    case LEFT: return x + g * w;
    case RIGHT: return g * w - x;
    case BOTTOM: return y + g * w;
    default: return g * w - y;
  }
}

/** One bit for each plane vertex v is outside of, the sides at g. */
function outcode(v, g) {
  let bits = 0;
  for (let plane = NEAR; plane <= TOP; plane++) {
    if (inside(v, plane, plane <= FAR ? 1 : g) < 0) bits |= 1 << plane;
  }
  return bits;
}

const polygon = new Uint32Array(9), cut = new Uint32Array(9);

function clipTriangle(frame, t, guard) {
  const idx = frame.indices;
  const a = idx[3 * t], b = idx[3 * t + 1], c = idx[3 * t + 2];
  // Wholly outside one plane of the view volume: nothing to draw.
  if (outcode(a, 1) & outcode(b, 1) & outcode(c, 1)) return;
  // The planes of the guard band it crosses.
  const crossing = outcode(a, guard) | outcode(b, guard) | outcode(c, guard);
  if (crossing === 0) return emit(a, b, c, t);
  polygon[0] = a;
  polygon[1] = b;
  polygon[2] = c;
  let n = 3;
  for (let plane = NEAR; plane <= TOP && n > 0; plane++) {
    if (crossing & (1 << plane)) n = clipPolygon(n, plane, plane <= FAR ? 1 : guard);
  }
  // What is left is convex: a fan from its first corner.
  for (let i = 1; i + 1 < n; i++) emit(polygon[0], polygon[i], polygon[i + 1], t);
}

// Sutherland-Hodgman: the part of the polygon inside one plane. Each
// edge that crosses it gains a vertex where it does.
function clipPolygon(n, plane, g) {
  let m = 0;
  for (let i = 0; i < n; i++) {
    const from = polygon[i], to = polygon[(i + 1) % n];
    const dFrom = inside(from, plane, g), dTo = inside(to, plane, g);
    if (dFrom >= 0) cut[m++] = from;
    if ((dFrom >= 0) !== (dTo >= 0)) {
      // Blend from the end inside, so that the two triangles sharing
      // this edge make the very same vertex.
      cut[m++] = dFrom >= 0 ? newVertex(from, to, dFrom / (dFrom - dTo)) : newVertex(to, from, dTo / (dTo - dFrom));
    }
  }
  polygon.set(cut.subarray(0, m));
  return m;
}

/** A new vertex on the edge from a to b, t of the way along; its number. */
function newVertex(a, b, t) {
  const v = record(a, b, t);
  clip = grow(clip, 4 * (v + 1));
  for (let k = 0; k < 4; k++) clip[4 * v + k] = clip[4 * a + k] + t * (clip[4 * b + k] - clip[4 * a + k]);
  return v;
}
