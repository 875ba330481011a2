// Sampled at the pixels' corners (k) instead of their centres (k + 0.5): the whole
// picture shifts by half a pixel.
export const changes = [['const firstCentre = (c) => Math.ceil(f32(c - 0.5));', 'const firstCentre = (c) => Math.ceil(c);']];
