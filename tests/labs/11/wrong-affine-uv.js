// Texture coordinates blended in screen space, without perspective correction: the
// texture swims and bends across a plane seen at an angle.
export const changes = [
  [
    `  const q0 = l0 * wa, q1 = l1 * wb, q2 = l2 * wc;
  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;`,
    `  const k0 = l0, k1 = l1, k2 = l2;`,
  ],
];
