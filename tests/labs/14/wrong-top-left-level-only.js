// The top-left rule half done: a centre on a top edge (level, inside below) is
// in, one on a left edge is out like one on a right edge. Where two triangles
// share an edge that is not level, neither takes the centres on it: a crack.
export const changes = [['return (ay === by && bx > ax) || by < ay ? 0 : -1;', 'return ay === by && bx > ax ? 0 : -1;']];
