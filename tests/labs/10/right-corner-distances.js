// Correct, written otherwise: setUp keeps each corner's w (not 1/w) and the
// weights are λ_i divided by w_i, made to sum to 1; the normal is made unit
// with Math.hypot; the lights are summed into one total per channel before
// the ambient is added.
export const differs = 'weights from λ / w with w kept per corner; diffuse and specular summed over the lights first';
export const changes = [
  [`  invW[k] = frame.screenInvW[v];`, `  invW[k] = 1 / frame.screenInvW[v]; // w itself`],
  [`  const q0 = l0 * invW[0], q1 = l1 * invW[1], q2 = l2 * invW[2];`, `  const q0 = l0 / invW[0], q1 = l1 / invW[1], q2 = l2 / invW[2];`],
  [`  normalize(normal, normal);
  shade(`, `  const length = Math.hypot(normal[0], normal[1], normal[2]);
  for (let j = 0; j < 3; j++) normal[j] /= length;
  shade(`],
  [`const toEye = [0, 0, 0], toLight = [0, 0, 0], mirror = [0, 0, 0];`, `const toEye = [0, 0, 0], toLight = [0, 0, 0], mirror = [0, 0, 0], lit = [0, 0, 0];`],
  [`  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k];
  for (const light of lights) {`, `  lit.fill(0);
  for (const light of lights) {`],
  [`    for (let k = 0; k < 3; k++) out[k] += (diffuse * nl * albedo[k] + highlight) * light.color[k];
  }`, `    for (let k = 0; k < 3; k++) lit[k] += (diffuse * nl * albedo[k] + highlight) * light.color[k];
  }
  for (let k = 0; k < 3; k++) out[k] = ambient * albedo[k] + lit[k];`],
];
