// fovY taken as the angle from the middle to the top: tan(fovY)
// where tan(fovY / 2) belongs, and the view twice as narrow or worse.
export const changes = [['const f = 1 / Math.tan((fovY * Math.PI) / 360);', 'const f = 1 / Math.tan((fovY * Math.PI) / 180);']];
