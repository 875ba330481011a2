// Lab 10: Phong shading. The raster stage lights every pixel: the
// view-space position and normal blended from the corners,
// perspective-correctly, the normal made unit again, and the Phong
// model there. Coverage and the depth test are given (./coverage.js).
import { drawTriangles } from './coverage.js';
import { dot, normalize, subtract } from './helpers.js';

export default function raster(frame) {
  drawTriangles(frame, setUp, shadePixel);
}

// The triangle's corners: view-space positions and normals, and 1/w.
const P = [[0, 0, 0], [0, 0, 0], [0, 0, 0]], N = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
const invW = [0, 0, 0];

function setUp(frame, a, b, c) {
  corner(frame, 0, a);
  corner(frame, 1, b);
  corner(frame, 2, c);
}

function corner(frame, k, v) {
  for (let j = 0; j < 3; j++) {
    P[k][j] = frame.positions[3 * v + j];
    N[k][j] = frame.normals[3 * v + j];
  }
  invW[k] = frame.screenInvW[v];
}

const point = [0, 0, 0], normal = [0, 0, 0];

/** The colour at the pixel whose screen barycentrics are l0, l1, l2, into out. */
function shadePixel(frame, l0, l1, l2, out) {
  // Perspective-correct: blend attribute / w and 1 / w, then divide.
  const q0 = l0 * invW[0], q1 = l1 * invW[1], q2 = l2 * invW[2];
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;
  for (let j = 0; j < 3; j++) {
    point[j] = k0 * P[0][j] + k1 * P[1][j] + k2 * P[2][j];
    normal[j] = k0 * N[0][j] + k1 * N[1][j] + k2 * N[2][j];
  }
  // A blend of unit normals is shorter than 1 between the corners.
  normalize(normal, normal);
  shade(out, point, normal, frame.material, frame.lights);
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
