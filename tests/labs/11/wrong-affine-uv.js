// Texture coordinates blended in screen space, without perspective correction: the
// texture swims and bends across a plane seen at an angle.
export const changes = [
  [
    `      const q0 = (e0 / area) * wa, q1 = (e1 / area) * wb, q2 = (e2 / area) * wc;
      const s = q0 + q1 + q2;
      const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;`,
    `      const k0 = e0 / area, k1 = e1 / area, k2 = e2 / area;`,
  ],
];
