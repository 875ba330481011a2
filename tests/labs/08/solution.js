// Lab 8: Gouraud shading. The view stage: the camera transform and
// back-face culling (given), then a normal for every vertex from the
// faces around it, and the Phong model at every vertex.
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

// Every face adds its cross product to its three corners: its length
// is twice the face's area, so large faces weigh more. Then each sum
// is made a unit vector.
function vertexNormals(frame) {
  const n = frame.normals, idx = frame.indices;
  n.fill(0);
  for (let t = 0; t < frame.triangleCount; t++) {
    corners(frame, t);
    for (let k = 0; k < 3; k++) {
      const v = 3 * idx[3 * t + k];
      n[v] += face[0];
      n[v + 1] += face[1];
      n[v + 2] += face[2];
    }
  }
  for (let v = 0; v < n.length; v += 3) {
    q[0] = n[v];
    q[1] = n[v + 1];
    q[2] = n[v + 2];
    normalize(q, q);
    n[v] = q[0];
    n[v + 1] = q[1];
    n[v + 2] = q[2];
  }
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
