// The translation written where a row-major matrix keeps it, in the bottom row:
// with the frame's column-major layout that is m[3], m[7], m[11], which move nothing.
export const changes = [['m[12] = tx;\n  m[13] = ty;\n  m[14] = tz;', 'm[3] = tx;\n  m[7] = ty;\n  m[11] = tz;']];
