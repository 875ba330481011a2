// The eye taken to be straight ahead along +z from every pixel, as it is
// for an orthographic camera: with perspective, the highlights slide away
// from where the surface mirrors the light into the eye.
export const changes = [[`  for (let k = 0; k < 3; k++) toEye[k] = -p[k];
  normalize(toEye, toEye);`, `  toEye[0] = 0;
  toEye[1] = 0;
  toEye[2] = 1;`]];
