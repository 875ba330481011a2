// The light's direction added to the normal instead of mirrored about
// it: R = 2 (N.L) N + L.
export const changes = [[`2 * nl * n[k] - toLight[k]`, `2 * nl * n[k] + toLight[k]`]];
