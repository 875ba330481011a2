// The eye's level distance taken as the whole distance, not d cos(elevation):
// the eye leaves the sphere round the target, farther the higher it goes.
export const changes = [['const level = distance * Math.cos(elevation);', 'const level = distance;']];
