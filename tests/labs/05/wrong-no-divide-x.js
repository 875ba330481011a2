// x never divided by w: far points drift out from the middle
// instead of in towards it.
export const changes = [['const x = clip[0] / w, y', 'const x = clip[0], y']];
