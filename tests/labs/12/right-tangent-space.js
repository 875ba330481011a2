// Correct, written otherwise: the tilted normal built in tangent space, as
// normal maps store it, (-s dh/dx, -s dh/dy, 1) made unit, and then turned
// into view space by the matrix whose columns are t, b = handedness (n x t)
// and n; the slope as the difference of the heights blended along the
// other axis, the patch's two edges.
export const differs = 'the tilt built in tangent space and turned by the TBN matrix; the slope as a difference of blended edges';
export const changes = [
  [`    cross(B, N, T);
    for (let k = 0; k < 3; k++) N[k] -= BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);
    normalize(N);`, `    cross(B, N, T);
    const x = -BUMP_SCALE * slope[0], y = -BUMP_SCALE * slope[1], length = Math.hypot(x, y, 1);
    for (let k = 0; k < 3; k++) N[k] = (x * T[k] + y * handedness * B[k] + N[k]) / length;`],
  [`  out[0] = (h10 - h00) * (1 - f.fy) + (h11 - h01) * f.fy;
  out[1] = (h01 - h00) * (1 - f.fx) + (h11 - h10) * f.fx;`, `  const lerp = (p, q, s) => p + s * (q - p);
  out[0] = lerp(h10, h11, f.fy) - lerp(h00, h01, f.fy);
  out[1] = lerp(h01, h11, f.fx) - lerp(h00, h10, f.fx);`],
];
