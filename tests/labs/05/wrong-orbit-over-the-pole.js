// Elevation never held short of the poles: a drag past straight
// up tips the camera over and turns the picture upside down.
export const changes = [['  elevation = Math.min(LIMIT, Math.max(-LIMIT, elevation));\n', '']];
