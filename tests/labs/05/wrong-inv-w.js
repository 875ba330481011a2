// w handed on where 1/w belongs: positions and depth are right, but the raster
// stage interpolates by it, so textures swim across every face seen at a slant.
export const changes = [['out[3] = 1 / w;', 'out[3] = w;']];
