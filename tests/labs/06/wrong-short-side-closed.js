// The upper short side a -> m closed at the bottom: it keeps the row whose centre
// lies on the middle corner. A level bottom on a row of centres then draws that
// row, which belongs to the triangle below; a level top on a row of centres
// follows the level edge a -> m there, which has no x, and loses its first row.
export const changes = [['const middle = Math.min(Math.max(firstCentre(m.y), top), frame.height);', 'const middle = Math.min(Math.max(Math.floor(m.y - 0.5) + 1, top), frame.height);']];
