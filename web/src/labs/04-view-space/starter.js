// Lab 4: View space. The view stage: the camera transform, back-face
// culling, the painter's algorithm and flat shading.
//
// Afterwards the eye is at the origin looking down -z, with +y up
// and +x to the right. frame.camera says where the eye is (eye,
// target, up, world space); frame.lights are already in view space.
import { cross, dot, normalize, phong, subtract, transformPoint } from './helpers.js';

/**
 * The view matrix: world space to view space for an eye at `eye`
 * looking at `target`, `up` pointing roughly up. 16 numbers,
 * column-major: (row r, column c) is m[4 * c + r].
 */
export function lookAt(eye, target, up) {
  // TODO: the camera's right, up and backward axes as the rows of
  // the rotation, and the eye moved to the origin.
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/** Is triangle (a, b, c), in view space, facing the eye? */
export function facesTheEye(a, b, c, projection) {
  // TODO: front faces wind counter-clockwise as the eye sees them.
  return true;
}

export default function view(frame) {
  toViewSpace(frame, lookAt(frame.camera.eye, frame.camera.target, frame.camera.up));
  cullBackFaces(frame);
  if (!frame.depth) paintersSort(frame);
  if (frame.shading === 'flat') lightFaces(frame);
}

// ---- given: moving the vertices (Lab 1's work) ---------------------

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

/** Triangle t's corners, in view space, into a, b, c. */
function corners(frame, t) {
  const p = frame.positions, idx = frame.indices;
  for (const [k, out] of [[0, a], [1, b], [2, c]]) {
    const v = 3 * idx[3 * t + k];
    out[0] = p[v];
    out[1] = p[v + 1];
    out[2] = p[v + 2];
  }
}

// ---- yours ----------------------------------------------------------

function cullBackFaces(frame) {
  const T = frame.triangleCount;
  frame.setVisibleCount(T); // room for every triangle (moves the arrays)
  const visible = frame.visible;
  let kept = 0;
  for (let t = 0; t < T; t++) {
    // TODO: keep t only when culling is off or it faces the eye.
    visible[kept++] = t;
  }
  frame.setVisibleCount(kept);
}

function paintersSort(frame) {
  // TODO: frame.visible, farthest first.
}

const normal = [0, 0, 0], ab = [0, 0, 0], ac = [0, 0, 0], centre = [0, 0, 0], rgb = [0, 0, 0];

function lightFaces(frame) {
  const { faceColors, material, lights } = frame;
  for (const t of frame.visible) {
    corners(frame, t);
    // TODO: the face's unit normal (towards the eye) and its centre.
    phong(rgb, centre, normal, material.albedo, material, lights);
    faceColors[3 * t] = rgb[0];
    faceColors[3 * t + 1] = rgb[1];
    faceColors[3 * t + 2] = rgb[2];
  }
}
