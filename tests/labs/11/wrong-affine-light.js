// The texture coordinates blended perspective-correctly, but the light from
// the corners with the screen's own weights: on a surface going away from
// the eye, the far corners' light spreads over rows that belong near.
export const changes = [
  [`  out[0] = texel[0] * (k0 * light[3 * a] + k1 * light[3 * b] + k2 * light[3 * c]);
  out[1] = texel[1] * (k0 * light[3 * a + 1] + k1 * light[3 * b + 1] + k2 * light[3 * c + 1]);
  out[2] = texel[2] * (k0 * light[3 * a + 2] + k1 * light[3 * b + 2] + k2 * light[3 * c + 2]);`, `  out[0] = texel[0] * (l0 * light[3 * a] + l1 * light[3 * b] + l2 * light[3 * c]);
  out[1] = texel[1] * (l0 * light[3 * a + 1] + l1 * light[3 * b + 1] + l2 * light[3 * c + 1]);
  out[2] = texel[2] * (l0 * light[3 * a + 2] + l1 * light[3 * b + 2] + l2 * light[3 * c + 2]);`],
];
