// The face's normal left as the cross product, not made unit: its length is twice
// the triangle's area, so big faces are lit too brightly and small ones too dimly.
export const changes = [['    normalize(normal, normal);\n', '']];
