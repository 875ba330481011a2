// Degrees taken for radians: Math.cos and Math.sin given the angle as it comes.
export const changes = [['const radians = (degrees) => (degrees * Math.PI) / 180;', 'const radians = (degrees) => degrees;']];
