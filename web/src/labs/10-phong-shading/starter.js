// Lab 10: Phong shading. The raster stage lights every pixel: the
// view-space position and normal blended from the corners,
// perspective-correctly, the normal made unit again, and the Phong
// model there.
//
// Coverage and the depth test are given (Labs 6 and 7), in the
// coverage.js tab: drawTriangles calls setUp once per triangle and
// shadePixel for every pixel it draws, with the screen's barycentrics
// l0, l1, l2 of corners a, b, c (they sum to 1). frame.positions and
// frame.normals are in view space, the eye at the origin;
// frame.screenInvW holds each corner's 1 / w.
import { drawTriangles } from './coverage.js';
import { dot, normalize, subtract } from './helpers.js';

export default function raster(frame) {
  drawTriangles(frame, setUp, shadePixel);
}

// The triangle's corners: view-space positions and normals, and 1/w.
const P = [[0, 0, 0], [0, 0, 0], [0, 0, 0]], N = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
const invW = [0, 0, 0];

function setUp(frame, a, b, c) {
  // TODO: corners a, b, c's positions and normals into P and N, their
  // 1 / w into invW.
}

const point = [0, 0, 0], normal = [0, 0, 0];

/** The colour at the pixel whose screen barycentrics are l0, l1, l2, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  // TODO: the perspective-correct weights; the point and the normal
  // they blend; the normal made unit again; then shade().
  shade(out, point, normal, frame.material, frame.lights);
}

const toEye = [0, 0, 0], toLight = [0, 0, 0], mirror = [0, 0, 0];

/** The Phong model at point p with unit normal n (view space), r g b into out. */
function shade(out, p, n, material, lights) {
  const { albedo, ambient, diffuse, specular, shininess } = material;
  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k];
  for (const light of lights) {
    // TODO: L towards the light, the diffuse term, R and the specular
    // term, times light.color (as in Lab 8, now at every pixel).
  }
  for (let k = 0; k < 3; k++) out[k] = Math.min(out[k], 1);
}
