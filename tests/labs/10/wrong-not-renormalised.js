// The blended normal is used as it comes: between the corners it is
// shorter than 1, and the middle of every face goes dark.
export const changes = [[`  normalize(normal, normal);
  shade(`, `  shade(`]];
