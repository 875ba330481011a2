// The view stage (A4, A8): the camera transform, back-face culling,
// the painter's sort when there is no z-buffer, and lighting: once
// per face (flat) or once per vertex (Gouraud). Afterwards the eye
// is at the origin, looking down -z.
import { cross, dot, normalize, phong, subtract } from './helpers.js';
import { transformDirection, transformPoint } from './helpers.js';

// Vectors made once and reused for every triangle and vertex.
const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0];
const ab = [0, 0, 0], ac = [0, 0, 0], normal = [0, 0, 0];
const centre = [0, 0, 0];
const rgb = [0, 0, 0], q = [0, 0, 0], WHITE = [1, 1, 1];
// Each triangle's key for the painter's sort.
let depthKeys = new Float64Array(0);

export default function view(frame) {
  toViewSpace(frame);
  cullBackFaces(frame);
  const { shading } = frame;
  if (!frame.depth && shading !== 'wireframe') paintersSort(frame);
  if (shading === 'flat') lightFaces(frame);
  const perVertex = shading === 'gouraud' || shading === 'textured';
  if (perVertex) lightVertices(frame);
}

function toViewSpace(frame) {
  const V = frame.viewMatrix, p = frame.positions;
  for (let i = 0; i < p.length; i += 3) {
    transformPoint(q, V, p[i], p[i + 1], p[i + 2]);
    p[i] = q[0];
    p[i + 1] = q[1];
    p[i + 2] = q[2];
  }
  // The camera is rigid: directions turn by its rotation alone.
  turnAll(frame.normals, V);
  turnAll(frame.tangents, V);
}

function turnAll(d, V) {
  for (let i = 0; i < d.length; i += 3) {
    normalize(q, transformDirection(q, V, d[i], d[i + 1], d[i + 2]));
    d[i] = q[0];
    d[i + 1] = q[1];
    d[i + 2] = q[2];
  }
}

/** Vertex v of an x y z stream into out. */
function load(out, stream, v) {
  out[0] = stream[3 * v];
  out[1] = stream[3 * v + 1];
  out[2] = stream[3 * v + 2];
}

/** Triangle t's corners into a, b, c; its normal (not unit) into normal. */
function corners(frame, t) {
  const p = frame.positions, idx = frame.indices;
  load(a, p, idx[3 * t]);
  load(b, p, idx[3 * t + 1]);
  load(c, p, idx[3 * t + 2]);
  cross(normal, subtract(ab, b, a), subtract(ac, c, a));
}

// Seen from the eye, a front face winds counter-clockwise, so its
// normal points back towards the eye: N . (a - eye) < 0, with the
// eye at the origin. Orthographic: the eye looks along -z from
// everywhere; the normal must face +z.
function facesTheEye(frame) {
  if (frame.camera.projection === 'orthographic') return normal[2] > 0;
  return dot(normal, a) < 0;
}

function cullBackFaces(frame) {
  const T = frame.triangleCount;
  frame.setVisibleCount(T); // room for every triangle (moves the arrays)
  const visible = frame.visible;
  let kept = 0;
  for (let t = 0; t < T; t++) {
    if (frame.cull) {
      corners(frame, t);
      if (!facesTheEye(frame)) continue;
    }
    visible[kept++] = t;
  }
  frame.setVisibleCount(kept);
}

// Painter's algorithm: draw the farthest first, so nearer faces
// paint over them. Farther is more negative z; the key is the sum
// of the corners' z (3 times the centre's), added in float as the
// reference adds it.
function paintersSort(frame) {
  const p = frame.positions, idx = frame.indices, f32 = Math.fround;
  if (depthKeys.length < frame.triangleCount) {
    depthKeys = new Float64Array(frame.triangleCount);
  }
  for (const t of frame.visible) {
    const za = p[3 * idx[3 * t] + 2];
    const zb = p[3 * idx[3 * t + 1] + 2];
    const zc = p[3 * idx[3 * t + 2] + 2];
    depthKeys[t] = f32(f32(za + zb) + zc);
  }
  frame.visible.sort((s, t) => depthKeys[s] - depthKeys[t] || s - t);
}

// Flat shading: one colour per face, lit at its centre by its own
// normal.
function lightFaces(frame) {
  const { faceColors, material, lights } = frame;
  for (const t of frame.visible) {
    corners(frame, t);
    for (let k = 0; k < 3; k++) centre[k] = (a[k] + b[k] + c[k]) / 3;
    if (dot(normal, normal) === 0) {
      // A face of no area has no normal to light it by: ambient
      // only.
      const { ambient, albedo } = material;
      for (let k = 0; k < 3; k++) rgb[k] = ambient * albedo[k];
    } else {
      // With culling off a face may be seen from behind: light the
      // side seen.
      if (!facesTheEye(frame)) {
        for (let k = 0; k < 3; k++) normal[k] = -normal[k];
      }
      normalize(normal, normal);
      phong(rgb, centre, normal, material.albedo, material, lights);
    }
    faceColors[3 * t] = rgb[0];
    faceColors[3 * t + 1] = rgb[1];
    faceColors[3 * t + 2] = rgb[2];
  }
}

// Gouraud: light every vertex; the raster stage blends the colours
// across each face. Textured shading lights white: the texture
// gives the colour.
function lightVertices(frame) {
  const { positions, normals, colors, material, lights } = frame;
  const albedo = frame.shading === 'textured' ? WHITE : material.albedo;
  for (let v = 0; v < frame.vertexCount; v++) {
    load(a, positions, v);
    load(b, normals, v);
    phong(rgb, a, b, albedo, material, lights);
    colors[3 * v] = rgb[0];
    colors[3 * v + 1] = rgb[1];
    colors[3 * v + 2] = rgb[2];
  }
}
