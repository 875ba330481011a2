// The middle corner's side told by its x against the top corner's instead of by
// the cross product: right for a triangle whose long edge leans the other way,
// and for one that leans the same way an empty span (left edge right of the
// right one) on every row.
export const changes = [['const midRight = area > 0;', 'const midRight = m.x > a.x;']];
