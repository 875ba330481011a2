// The tilted normal used as it comes, not made unit again: wherever the
// height map slopes, it is longer than 1, and the grooves and edges of the
// bricks light brighter than the flat tops would let them.
export const changes = [[`    for (let k = 0; k < 3; k++) N[k] -= BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);
    normalize(N);`, `    for (let k = 0; k < 3; k++) N[k] -= BUMP_SCALE * (slope[0] * T[k] + slope[1] * handedness * B[k]);`]];
