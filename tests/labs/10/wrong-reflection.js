// R taken as L mirrored through the surface instead of about the
// normal: L - 2 (N.L) N, which points into it.
export const changes = [[`2 * nl * n[k] - toLight[k]`, `toLight[k] - 2 * nl * n[k]`]];
