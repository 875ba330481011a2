// No fill rule: every centre on an edge is inside, so the two triangles that
// share the edge both draw it.
export const changes = [['return (ay === by && bx > ax) || by < ay ? 0 : -1;', 'return 0;']];
