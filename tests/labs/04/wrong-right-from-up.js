// The right axis as up x forward instead of forward x up: it points left, the
// true up it makes points down, and the picture comes out turned upside down.
export const changes = [['cross([0, 0, 0], forward, up)', 'cross([0, 0, 0], up, forward)']];
