// Correct, and written otherwise: barycentric weights b = E / A first, then
// z = za + b1 (zb - za) + b2 (zc - za) in doubles, rounded once; the pixels with
// and without a z-buffer in two loops of their own.
export const differs = 'barycentric weights E / A, and a separate loop for a frame without a z-buffer';
export const changes = [
  ['  const za = frame.screenZ[a];\n  const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;',
   '  const za = frame.screenZ[a], zab = frame.screenZ[b] - za, zac = frame.screenZ[c] - za;'],
  [`      const p = y * width + x;
      if (depth) {
        const z = f32(za + (e1 * dzb + e2 * dzc));
        if (!(z < depth[p])) continue; // a tie stays with the one drawn first
        depth[p] = z;
      }
      color[p] = colour;`, `      const p = y * width + x;
      if (!depth) {
        color[p] = colour;
        continue;
      }
      const b1 = e1 / area, b2 = e2 / area;
      const z = f32(za + b1 * zab + b2 * zac);
      if (z < depth[p]) {
        depth[p] = z;
        color[p] = colour;
      }`],
];
