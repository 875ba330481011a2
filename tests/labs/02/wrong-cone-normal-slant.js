// The cone's normal written (1, 2) instead of (2, 1): it leans the way the slant
// runs instead of across it, so the side is lit as if it were nearly flat.
export const changes = [['(t) => [1 - t, 2 * t - 1, 2, 1]', '(t) => [1 - t, 2 * t - 1, 1, 2]']];
