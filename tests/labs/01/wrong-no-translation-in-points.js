// Vertices moved as directions, with w = 0: the translation column is never
// added, so every object turns and stretches where it is but stays at the origin.
export const changes = [['M[8] * z + M[12];', 'M[8] * z;'], ['M[9] * z + M[13];', 'M[9] * z;'], ['M[10] * z + M[14];', 'M[10] * z;']];
