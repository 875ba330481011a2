// Degrees taken for radians: Math.cos and Math.sin given the world angles as
// they come, so every object is carried round by the wrong angle.
export const changes = [['const radians = (degrees) => (degrees * Math.PI) / 180;', 'const radians = (degrees) => degrees;']];
