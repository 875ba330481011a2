// Correct, and written otherwise: the first form of the blend,
// (E0 za + E1 zb + E2 zc) / A, in doubles and rounded once, the three corners'
// depths read after the winding is settled; the test written as "not nearer:
// skip".
export const differs = 'the depth as (E0 za + E1 zb + E2 zc) / A, the test as z >= depth[p]';
export const changes = [
  ['  const za = frame.screenZ[a];\n  const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;',
   '  const za = frame.screenZ[a], zb = frame.screenZ[b], zc = frame.screenZ[c];'],
  [`        const z = f32(za + (e1 * dzb + e2 * dzc));
        if (!(z < depth[p])) continue; // a tie stays with the one drawn first`, `        const z = f32((e0 * za + e1 * zb + e2 * zc) / area);
        if (z >= depth[p]) continue; // a tie stays with the one drawn first`],
];
