// The planes a triangle crosses taken as those all three corners are
// beyond (&) rather than any of them (|): a triangle with a corner
// behind the eye is handed on uncut, that corner divided by its w.
export const changes = [[`  const crossing = outcode(a, guard) | outcode(b, guard) | outcode(c, guard);`, `  const crossing = outcode(a, guard) & outcode(b, guard) & outcode(c, guard);`]];
