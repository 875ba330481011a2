// Orthographic culling as if in perspective: the eye is not at the origin there, so
// faces near the edge of the view are culled or kept wrongly.
export const changes = [["  if (projection === 'orthographic') return n[2] > 0;\n", '']];
