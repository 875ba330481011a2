// Correct, written otherwise: the whole turns taken off are the nearest
// whole numbers to corner a's coordinates (Math.round), so the corners sit
// around 0 rather than above it; the weights k from one reciprocal of their
// sum; and the nearest texel found from the whole coordinate, its texel
// number wrapped instead of the coordinate.
export const differs = 'whole turns rounded off, not floored; one reciprocal for the weights; nearest wraps the texel number, not the coordinate';
export const changes = [
  [`  const su = repeat ? Math.floor(uvs[2 * a]) : 0, sv = repeat ? Math.floor(uvs[2 * a + 1]) : 0;`,
   `  const su = repeat ? Math.round(uvs[2 * a]) : 0, sv = repeat ? Math.round(uvs[2 * a + 1]) : 0;`],
  [`  const s = q0 + q1 + q2;
  const k0 = q0 / s, k1 = q1 / s, k2 = q2 / s;`,
   `  const r = 1 / (q0 + q1 + q2);
  const k0 = q0 * r, k1 = q1 * r, k2 = q2 * r;`],
  [`  const i = index(Math.floor(wrap(u, t.wrap) * t.width), t.width, t.wrap);
  const j = index(Math.floor(wrap(v, t.wrap) * t.height), t.height, t.wrap);`,
   `  const repeat = t.wrap === 'repeat';
  const i = index(Math.floor((repeat ? u : wrap(u, t.wrap)) * t.width), t.width, t.wrap);
  const j = index(Math.floor((repeat ? v : wrap(v, t.wrap)) * t.height), t.height, t.wrap);`],
];
