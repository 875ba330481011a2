// The -y face's second axis copied from the +y face: s x t points up, into
// the cube, and the bottom's two triangles run clockwise seen from below.
export const changes = [['[[0, -1, 0], [1, 0, 0], [0, 0, 1]], // -y', '[[0, -1, 0], [1, 0, 0], [0, 0, -1]], // -y']];
