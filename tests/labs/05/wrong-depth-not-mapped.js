// z/w left in -1..1 where the window depth runs 0..1.
export const changes = [['out[2] = z * 0.5 + 0.5;', 'out[2] = z;']];
