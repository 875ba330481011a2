// The screen's barycentrics used as they are, with no perspective
// correction: far from the eye the blend runs ahead of the surface.
export const changes = [[`  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;`, `  const k0 = l0, k1 = l1, k2 = l2;`]];
