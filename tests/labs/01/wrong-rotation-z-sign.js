// The rotation about z with the signs of sin swapped: x turns towards -y, so
// the spinning tetrahedra turn clockwise where they should turn counter-clockwise.
export const changes = [['m[0] = c; m[4] = -s;\n  m[1] = s; m[5] = c;', 'm[0] = c; m[4] = s;\n  m[1] = -s; m[5] = c;']];
