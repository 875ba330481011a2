// A triangle that crosses the near plane is dropped instead of cut:
// a hole opens wherever a surface comes close to the eye.
export const changes = [[`  if (crossing === 0) return emit(a, b, c, t);
`, `  if (crossing === 0) return emit(a, b, c, t);
  if (crossing & (1 << NEAR)) return;
`]];
