// Started from the triangle list, in object space, instead of where the object
// stage left each vertex: the object's own scale, rotation and translation are lost.
export const changes = [['      transformPoint(q, W, p[i], p[i + 1], p[i + 2]);', '      const l = frame.listPositions;\n      transformPoint(q, W, l[i], l[i + 1], l[i + 2]);']];
