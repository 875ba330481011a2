// Lab 5: Perspective and cameras. The screen stage's projection,
// perspective divide and viewport, and the orbit a mouse drag
// turns the camera by.
//
// Matrices are 16 numbers in column-major order, as the frame
// keeps its own: element (row r, column c) is m[4 * c + r].
import { transformPoint4 } from './helpers.js';

/**
 * View space to clip space, the eye at the origin looking down
 * -z. fovY is the whole vertical angle in degrees, aspect is
 * width / height. A point at z = -near lands on z/w = -1, one at
 * z = -far on z/w = 1; w is its distance in front of the eye, -z.
 */
export function perspective(fovY, aspect, near, far) {
  // TODO
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/**
 * Clip space to the screen: writes into out the pixel x (0 at the
 * left edge, width at the right), the pixel y (0 at the top,
 * height at the bottom), the window depth (0 at near, 1 at far)
 * and 1/w.
 */
export function toPixels(out, clip, width, height) {
  // TODO: for now, x and y as they are, in pixels from the
  // top-left corner, all at the middle depth.
  out[0] = clip[0];
  out[1] = clip[1];
  out[2] = 0.5;
  out[3] = 1;
}

/**
 * The camera after the mouse moved dx pixels right and dy down
 * while dragging: the eye turns round the target, 0.5 degrees a
 * pixel, dx about the up axis (y) and dy up over the target,
 * never past 89 degrees from level; its distance stays. camera is
 * { eye, target, up }, each [x, y, z]; return a new one.
 */
export function orbit(camera, dx, dy) {
  // TODO
  return { eye: [...camera.eye], target: [...camera.target],
    up: [...camera.up] };
}

// ---- given: the stage ---------------------------------------

const clip = [0, 0, 0, 0], pixel = [0, 0, 0, 0];

export default function screen(frame) {
  const { camera, width, height } = frame;
  const P = perspective(camera.fovY, width / height, camera.near,
    camera.far);
  drawVisible(frame); // sizes the screen streams: read them after
  const { positions, screenXY, screenZ, screenInvW } = frame;
  for (let v = 0; v < frame.vertexCount; v++) {
    const i = 3 * v;
    transformPoint4(clip, P, positions[i], positions[i + 1],
      positions[i + 2]);
    toPixels(pixel, clip, width, height);
    // 24.8 fixed point: pixels times 256, rounded.
    screenXY[2 * v] = Math.round(pixel[0] * 256);
    screenXY[2 * v + 1] = Math.round(pixel[1] * 256);
    screenZ[v] = pixel[2];
    screenInvW[v] = pixel[3];
  }
}

// Every visible triangle is drawn as it is. The scenes here stay
// in front of the eye and near the screen, so none needs clipping
// (that is Lab 9).
function drawVisible(frame) {
  frame.setDrawCount(frame.visibleCount);
  const { visible, indices, drawTris, drawIds } = frame;
  for (let i = 0; i < frame.visibleCount; i++) {
    const t = visible[i];
    drawTris[3 * i] = indices[3 * t];
    drawTris[3 * i + 1] = indices[3 * t + 1];
    drawTris[3 * i + 2] = indices[3 * t + 2];
    drawIds[i] = t;
  }
}
