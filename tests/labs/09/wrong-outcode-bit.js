// Beyond the right side sets the left side's bit: a triangle with
// corners beyond both sides looks wholly outside one, and is lost.
export const changes = [[`    if (inside(v, plane, plane <= FAR ? 1 : g) < 0) bits |= 1 << plane;`, `    if (inside(v, plane, plane <= FAR ? 1 : g) < 0) bits |= 1 << (plane === RIGHT ? LEFT : plane);`]];
