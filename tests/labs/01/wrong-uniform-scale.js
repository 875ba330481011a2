// Every axis scaled by sx: the scale written as if it were always uniform.
export const changes = [['m[5] = sy;\n  m[10] = sz;', 'm[5] = sx;\n  m[10] = sx;']];
