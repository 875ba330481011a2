// segments + 1 columns spread over the full turn: the last one stops short
// of the first, and a sliver of every surface of revolution stays open.
export const changes = [['const a = (2 * Math.PI * ((i % segments) + shift)) / segments;', 'const a = (2 * Math.PI * (i + shift)) / (pole ? segments : segments + 1);']];
