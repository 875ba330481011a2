// The product indexed as if the matrices were row-major: on column-major arrays
// that computes b a, so every composition runs backwards: R = Rx Ry Rz and
// M = S R T, and the scaled, turned objects swing about the origin.
export const changes = [['m[4 * c + r] += a[4 * k + r] * b[4 * c + k];', 'm[4 * r + c] += a[4 * r + k] * b[4 * k + c];']];
