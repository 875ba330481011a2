// The vertices moved but the normals left as they were: lit as if never turned.
export const changes = [['    turn(frame.normals, W, first, end);\n', '']];
