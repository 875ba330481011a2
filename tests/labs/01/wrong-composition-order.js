// Composed the wrong way round: translate first, scale last, so the scale
// stretches the translation and the rotation swings the object about the origin.
export const changes = [['return multiply(T, multiply(R, S));', 'return multiply(S, multiply(R, T));']];
