// The painter's sort the wrong way round: nearest first, so the far faces are
// painted over the near ones.
export const changes = [['.sort((s, t) => depth(frame, s) - depth(frame, t));', '.sort((s, t) => depth(frame, t) - depth(frame, s));']];
