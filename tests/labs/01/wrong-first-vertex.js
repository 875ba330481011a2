// The vertex loop counts from 0 instead of from the object's first vertex: the
// first object is moved by every object's matrix in turn, the others not at all.
export const changes = [['for (let v = first; v < first + count; v++) {', 'for (let v = 0; v < count; v++) {']];
