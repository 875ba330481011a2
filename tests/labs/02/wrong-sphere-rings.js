// As many rings as segments: the sphere is tessellated twice as finely
// from pole to pole as it should be.
export const changes = [['const rings = Math.max(Math.floor(segments / 2), 2);', 'const rings = Math.max(segments, 2);']];
