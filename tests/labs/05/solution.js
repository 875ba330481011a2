// Lab 5, solved as a student would: the OpenGL perspective
// matrix, the divide by w and the viewport, and the orbit through
// the eye's azimuth and elevation round the target.
import { transformPoint4 } from './helpers.js';

export function perspective(fovY, aspect, near, far) {
  // The top of the view is at y = z tan(fovY / 2).
  const f = 1 / Math.tan((fovY * Math.PI) / 360);
  const depth = near - far;
  return [
    f / aspect, 0, 0, 0,
    0, f, 0, 0,
    0, 0, (far + near) / depth, -1,
    0, 0, (2 * far * near) / depth, 0,
  ];
}

export function toPixels(out, clip, width, height) {
  const w = clip[3];
  const x = clip[0] / w, y = clip[1] / w, z = clip[2] / w;
  out[0] = (x * 0.5 + 0.5) * width;
  out[1] = (0.5 - y * 0.5) * height; // y up becomes rows down
  out[2] = z * 0.5 + 0.5;
  out[3] = 1 / w;
}

const DEG = Math.PI / 180;
const LIMIT = 89 * DEG;

export function orbit(camera, dx, dy) {
  const { eye, target } = camera;
  const d = eye.map((e, k) => e - target[k]);
  const distance = Math.hypot(d[0], d[1], d[2]);
  // Azimuth about y, 0 on the +z side; elevation above level.
  let azimuth = Math.atan2(d[0], d[2]);
  let elevation = Math.asin(d[1] / distance);
  azimuth -= dx * 0.5 * DEG;
  elevation += dy * 0.5 * DEG;
  elevation = Math.min(LIMIT, Math.max(-LIMIT, elevation));
  const level = distance * Math.cos(elevation);
  return {
    eye: [
      target[0] + level * Math.sin(azimuth),
      target[1] + distance * Math.sin(elevation),
      target[2] + level * Math.cos(azimuth),
    ],
    target: [...target],
    up: [0, 1, 0],
  };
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
