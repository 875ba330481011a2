// No fill rule: each span runs up to and including the pixel of its right edge,
// so a pixel on an edge two triangles share is drawn by both.
export const changes = [['  for (let x = x0; x < x1; x++) frame.color[row + x] = colour;', '  for (let x = x0; x <= Math.min(x1, frame.width - 1); x++) frame.color[row + x] = colour;']];
