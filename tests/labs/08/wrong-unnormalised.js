// The summed face normals are used as they are: as long as twice the
// area around the vertex, not unit vectors.
export const changes = [[`    normalize(q, q);
    n[v] = q[0];`, `    n[v] = q[0];`]];
