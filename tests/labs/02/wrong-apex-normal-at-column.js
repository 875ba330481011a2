// A pole's vertices at the columns' angles, not the quads' middles: the point
// is the same, but at the cone's apex each slice gets the normal of its edge
// instead of its middle, and the light on the slant is shifted half a slice.
export const changes = [['const shift = pole ? 0.5 : 0;', 'const shift = 0;']];
