// The viewport's y not turned over: y up is taken for rows up, so row 0 is the
// bottom of the view and the picture comes out upside down.
export const changes = [['out[1] = (0.5 - y * 0.5) * height; // y up becomes rows down', 'out[1] = (0.5 + y * 0.5) * height;']];
