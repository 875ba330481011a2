// The rotation about x written transposed: y turns towards -z, so every turn
// about x goes the other way round and the tumbling tetrahedron tips backwards.
export const changes = [['m[5] = c; m[9] = -s;\n  m[6] = s; m[10] = c;', 'm[5] = c; m[9] = s;\n  m[6] = -s; m[10] = c;']];
