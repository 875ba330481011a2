// The row loop rewritten with a strict bound: the last column of every
// triangle's box is never drawn.
export const changes = [['x <= maxX; x++, p++', 'x < maxX; x++, p++']];
