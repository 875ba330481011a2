// Correct, written otherwise: no weights k. Each corner's u / w, v / w and
// light / w and its 1 / w are blended with the screen's weights, all affine on
// the screen, and each blend divided by that of 1 / w. Repeat keeps the
// fraction by the remainder made positive, and bilinear is a blend along x of
// two rows, then one along y.
export const differs = 'attributes over w blended and divided, instead of perspective-correct weights; bilinear as a lerp of two lerps';
export const changes = [
  [`  // Perspective-correct: weigh each corner by its 1/w, then rescale.
  const q0 = l0 * wa, q1 = l1 * wb, q2 = l2 * wc;
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;
  sample(frame.texture, k0 * ua + k1 * ub + k2 * uc, k0 * va + k1 * vb + k2 * vc, texel);
  out[0] = texel[0] * (k0 * light[3 * a] + k1 * light[3 * b] + k2 * light[3 * c]);
  out[1] = texel[1] * (k0 * light[3 * a + 1] + k1 * light[3 * b + 1] + k2 * light[3 * c + 1]);
  out[2] = texel[2] * (k0 * light[3 * a + 2] + k1 * light[3 * b + 2] + k2 * light[3 * c + 2]);`, `  // u / w, v / w, light / w and 1 / w are affine on the screen.
  const overW = (fa, fb, fc) => l0 * fa * wa + l1 * fb * wb + l2 * fc * wc;
  const invW = overW(1, 1, 1);
  sample(frame.texture, overW(ua, ub, uc) / invW, overW(va, vb, vc) / invW, texel);
  out[0] = (texel[0] * overW(light[3 * a], light[3 * b], light[3 * c])) / invW;
  out[1] = (texel[1] * overW(light[3 * a + 1], light[3 * b + 1], light[3 * c + 1])) / invW;
  out[2] = (texel[2] * overW(light[3 * a + 2], light[3 * b + 2], light[3 * c + 2])) / invW;`],
  [`  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : u - Math.floor(u);`,
   `  return mode === 'clamp' ? Math.min(Math.max(u, 0), 1) : ((u % 1) + 1) % 1;`],
  [`  clear(out);
  add(out, t.texels[j0 + i0], (1 - fx) * (1 - fy));
  add(out, t.texels[j0 + i1], fx * (1 - fy));
  add(out, t.texels[j1 + i0], (1 - fx) * fy);
  return add(out, t.texels[j1 + i1], fx * fy);`, `  const T = t.texels;
  for (let k = 0, shift = 0; k < 3; k++, shift += 8) {
    const c = (texel) => ((texel >>> shift) & 255) / 255;
    const below = c(T[j0 + i0]) + fx * (c(T[j0 + i1]) - c(T[j0 + i0]));
    const above = c(T[j1 + i0]) + fx * (c(T[j1 + i1]) - c(T[j1 + i0]));
    out[k] = below + fy * (above - below);
  }
  return out;`],
];
