// The profile's normal not made unit: the cone's (2, 1) is used as it is, the
// length of the square root of 5, and lights the slant more than twice too bright.
export const changes = [['const k = 1 / Math.hypot(nr, ny);', 'const k = 1;']];
