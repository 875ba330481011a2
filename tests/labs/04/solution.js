// Lab 4, solved as a student would: look-at from the camera's axes,
// culling by the winding the eye sees, a sort on depth, and each
// face lit once at its centre.
import { cross, dot, normalize, phong, subtract, transformPoint } from './helpers.js';

export function lookAt(eye, target, up) {
  const forward = normalize([0, 0, 0], subtract([0, 0, 0], target, eye));
  const right = normalize([0, 0, 0], cross([0, 0, 0], forward, up));
  const trueUp = cross([0, 0, 0], right, forward);
  return [
    right[0], trueUp[0], -forward[0], 0,
    right[1], trueUp[1], -forward[1], 0,
    right[2], trueUp[2], -forward[2], 0,
    -dot(right, eye), -dot(trueUp, eye), dot(forward, eye), 1,
  ];
}

const ab = [0, 0, 0], ac = [0, 0, 0], n = [0, 0, 0];

export function facesTheEye(a, b, c, projection) {
  cross(n, subtract(ab, b, a), subtract(ac, c, a));
  // Perspective: the normal points back at the eye, at the origin.
  // Orthographic: every ray runs along -z, so the normal faces +z.
  if (projection === 'orthographic') return n[2] > 0;
  return dot(n, a) < 0;
}

export default function view(frame) {
  toViewSpace(frame, lookAt(frame.camera.eye, frame.camera.target, frame.camera.up));
  cullBackFaces(frame);
  if (!frame.depth) paintersSort(frame);
  if (frame.shading === 'flat') lightFaces(frame);
}

const q = [0, 0, 0];

function toViewSpace(frame, V) {
  const p = frame.positions;
  for (let i = 0; i < p.length; i += 3) {
    transformPoint(q, V, p[i], p[i + 1], p[i + 2]);
    p[i] = q[0];
    p[i + 1] = q[1];
    p[i + 2] = q[2];
  }
}

const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0];

function corners(frame, t) {
  const p = frame.positions, idx = frame.indices;
  for (const [k, out] of [[0, a], [1, b], [2, c]]) {
    const v = 3 * idx[3 * t + k];
    out[0] = p[v];
    out[1] = p[v + 1];
    out[2] = p[v + 2];
  }
}

function cullBackFaces(frame) {
  const T = frame.triangleCount;
  frame.setVisibleCount(T);
  const visible = frame.visible;
  let kept = 0;
  for (let t = 0; t < T; t++) {
    corners(frame, t);
    if (frame.cull && !facesTheEye(a, b, c, frame.camera.projection)) continue;
    visible[kept++] = t;
  }
  frame.setVisibleCount(kept);
}

function depth(frame, t) {
  const p = frame.positions, idx = frame.indices;
  return p[3 * idx[3 * t] + 2] + p[3 * idx[3 * t + 1] + 2] + p[3 * idx[3 * t + 2] + 2];
}

function paintersSort(frame) {
  // View z is negative in front of the eye: the smallest is the farthest.
  const sorted = [...frame.visible].sort((s, t) => depth(frame, s) - depth(frame, t));
  frame.visible.set(sorted);
}

const normal = [0, 0, 0], centre = [0, 0, 0], rgb = [0, 0, 0];

function lightFaces(frame) {
  const { faceColors, material, lights } = frame;
  for (const t of frame.visible) {
    corners(frame, t);
    cross(normal, subtract(ab, b, a), subtract(ac, c, a));
    normalize(normal, normal);
    if (!facesTheEye(a, b, c, frame.camera.projection)) for (let k = 0; k < 3; k++) normal[k] = -normal[k];
    for (let k = 0; k < 3; k++) centre[k] = (a[k] + b[k] + c[k]) / 3;
    phong(rgb, centre, normal, material.albedo, material, lights);
    faceColors[3 * t] = rgb[0];
    faceColors[3 * t + 1] = rgb[1];
    faceColors[3 * t + 2] = rgb[2];
  }
}
