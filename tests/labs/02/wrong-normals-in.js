// The cylinder's side carries normals pointing at its axis.
export const changes = [['(t) => [1, 2 * t - 1, 1, 0]', '(t) => [1, 2 * t - 1, -1, 0]']];
