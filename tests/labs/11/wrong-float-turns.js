// Coordinates interpolated in float32 with their whole turns left on: near u =
// 10 000 a float has 10 bits of fraction left, and texels run together.
export const changes = [
  [
    `  const su = repeat ? Math.floor(uvs[2 * a]) : 0, sv = repeat ? Math.floor(uvs[2 * a + 1]) : 0;`,
    `  const su = 0, sv = 0;`,
  ],
  [
    `  sample(frame.texture, k0 * ua + k1 * ub + k2 * uc, k0 * va + k1 * vb + k2 * vc, texel);`,
    `  const f32 = Math.fround;
  sample(frame.texture, f32(f32(f32(k0 * ua) + f32(k1 * ub)) + f32(k2 * uc)), f32(f32(f32(k0 * va) + f32(k1 * vb)) + f32(k2 * vc)), texel);`,
  ],
];
