// Lab 8: Gouraud shading. The view stage lights every vertex: a
// normal for each one, averaged from the faces around it, then the
// Phong model at the vertex. The raster stage (the reference's) blends
// the three corners' colours across each face.
//
// frame.normals has room for x y z per vertex; during the checks it
// holds zeros until your stage writes it. frame.lights are in view
// space, like the positions after toViewSpace: the eye is at the
// origin.
import { cross, dot, normalize, subtract, transformPoint } from './helpers.js';

export default function view(frame) {
  toViewSpace(frame);
  cullBackFaces(frame);
  vertexNormals(frame);
  lightVertices(frame);
}

// ---- given: the camera transform and culling (Lab 4's work) ---------

const q = [0, 0, 0];
const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0];
const ab = [0, 0, 0], ac = [0, 0, 0], face = [0, 0, 0];

function toViewSpace(frame) {
  const V = frame.viewMatrix, p = frame.positions;
  for (let i = 0; i < p.length; i += 3) {
    transformPoint(q, V, p[i], p[i + 1], p[i + 2]);
    p[i] = q[0];
    p[i + 1] = q[1];
    p[i + 2] = q[2];
  }
}

/** Triangle t's corners into a, b, c, and (b - a) x (c - a) into face. */
function corners(frame, t) {
  const p = frame.positions, idx = frame.indices;
  for (const [k, out] of [[0, a], [1, b], [2, c]]) {
    const v = 3 * idx[3 * t + k];
    out[0] = p[v];
    out[1] = p[v + 1];
    out[2] = p[v + 2];
  }
  cross(face, subtract(ab, b, a), subtract(ac, c, a));
}

function cullBackFaces(frame) {
  const T = frame.triangleCount;
  frame.setVisibleCount(T);
  const visible = frame.visible;
  const orthographic = frame.camera.projection === 'orthographic';
  let kept = 0;
  for (let t = 0; t < T; t++) {
    corners(frame, t);
    const front = orthographic ? face[2] > 0 : dot(face, a) < 0;
    if (!frame.cull || front) visible[kept++] = t;
  }
  frame.setVisibleCount(kept);
}

// ---- yours ----------------------------------------------------------

/** A unit normal for every vertex into frame.normals, from the faces that share it. */
function vertexNormals(frame) {
  // TODO: add each face's (b - a) x (c - a) (corners(frame, t) puts
  // it in `face`) to its three corners, then make every sum a unit
  // vector.
}

const toEye = [0, 0, 0], toLight = [0, 0, 0], mirror = [0, 0, 0];

/** The Phong model at point p with unit normal n (view space), r g b into out. */
function shade(out, p, n, material, lights) {
  const { albedo, ambient, diffuse, specular, shininess } = material;
  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k];
  for (const light of lights) {
    // TODO: L towards the light (light.kind is 'directional' or
    // 'point'), the diffuse term, R and the specular term, times
    // light.color.
  }
  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
}

// ---- given: a colour for every vertex --------------------------------

const point = [0, 0, 0], normal = [0, 0, 0], rgb = [0, 0, 0];

function lightVertices(frame) {
  const { positions, normals, colors, material, lights } = frame;
  for (let v = 0; v < frame.vertexCount; v++) {
    for (let k = 0; k < 3; k++) {
      point[k] = positions[3 * v + k];
      normal[k] = normals[3 * v + k];
    }
    shade(rgb, point, normal, material, lights);
    colors[3 * v] = rgb[0];
    colors[3 * v + 1] = rgb[1];
    colors[3 * v + 2] = rgb[2];
  }
}
