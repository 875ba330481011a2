// The rotation about y turns the wrong way: z towards -x (the signs of sin swapped).
export const changes = [['m[0] = c; m[8] = s;\n  m[2] = -s; m[10] = c;', 'm[0] = c; m[8] = -s;\n  m[2] = s; m[10] = c;']];
