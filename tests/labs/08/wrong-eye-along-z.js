// The eye is taken to be straight ahead along +z from every vertex,
// as it is for an orthographic camera: with perspective, highlights
// slide away from where they belong.
export const changes = [[`  for (let k = 0; k < 3; k++) toEye[k] = -p[k];
  normalize(toEye, toEye);`, `  toEye[0] = 0;
  toEye[1] = 0;
  toEye[2] = 1;`]];
