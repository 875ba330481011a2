// Spans not cut at the framebuffer's sides: a span past the right side runs on into
// the next row, one past the left into the row before.
export const changes = [['const x0 = Math.max(firstCentre(xl), 0), x1 = Math.min(firstCentre(xr), frame.width);', 'const x0 = firstCentre(xl), x1 = firstCentre(xr);']];
