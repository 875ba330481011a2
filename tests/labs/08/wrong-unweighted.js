// Every face counts the same, whatever its area: each face normal is
// made a unit vector before it is added.
export const changes = [[`    corners(frame, t);
    for (let k = 0; k < 3; k++) {
      const v = 3 * idx[3 * t + k];`, `    corners(frame, t);
    normalize(face, face);
    for (let k = 0; k < 3; k++) {
      const v = 3 * idx[3 * t + k];`]];
