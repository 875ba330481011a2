// The translation written where a row-major matrix keeps it, m[3], m[7], m[11]:
// in the frame's column-major layout that is the bottom row, which moves
// nothing, so the world translation is lost and the objects stay put.
export const changes = [['  m[12] = tx;\n  m[13] = ty;\n  m[14] = tz;', '  m[3] = tx;\n  m[7] = ty;\n  m[11] = tz;']];
