// Only the diffuse term is kept from going negative: a light behind
// the surface still puts a highlight on it.
export const changes = [
  [`    if (nl <= 0) continue;
`, ``],
  [`(diffuse * nl * albedo[k] + highlight)`, `(diffuse * Math.max(nl, 0) * albedo[k] + highlight)`],
];
