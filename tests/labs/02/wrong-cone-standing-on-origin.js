// The cone's side from y = 0 to 2 over a base left at y = -1: the shape
// stands a unit too high, and its side no longer meets its base.
export const changes = [['(t) => [1 - t, 2 * t - 1, 2, 1]', '(t) => [1 - t, 2 * t, 2, 1]']];
