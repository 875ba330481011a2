// Spans rounded to the nearest pixel: a centre exactly on a left edge is left out,
// one exactly on a right edge taken, the top-left rule backwards.
export const changes = [['const x0 = Math.max(firstCentre(xl), 0), x1 = Math.min(firstCentre(xr), frame.width);', 'const x0 = Math.max(Math.round(xl), 0), x1 = Math.min(Math.round(xr), frame.width);']];
