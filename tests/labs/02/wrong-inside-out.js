// The sphere swept from the north pole to the south: every triangle runs
// clockwise seen from outside, consistently, so the surface is closed but
// faces in (its normals still point out).
export const changes = [['const latitude = Math.PI * (t - 0.5);', 'const latitude = Math.PI * (0.5 - t);']];
