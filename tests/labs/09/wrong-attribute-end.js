// The new vertex's position is blended from the right end, its other
// attributes from the wrong one: t of the way from b back towards a.
export const changes = [[`  const v = record(a, b, t);`, `  const v = record(b, a, t);`]];
