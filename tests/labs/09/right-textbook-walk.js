// Correct, and not the reference's walk: Sutherland-Hodgman in the textbook's
// order, edge by edge from the previous corner to the current one, adding the
// crossing and then the current corner when it is inside. It makes the same
// polygon as the solution, its corners turned round by one, so its fan from the
// first corner has other inner diagonals: a check must not tell them apart.
export const differs = 'the other textbook order of the Sutherland-Hodgman walk, so another fan of the same polygon';
export const changes = [[`  for (let i = 0; i < n; i++) {
    const from = polygon[i], to = polygon[(i + 1) % n];
    const dFrom = inside(from, plane, g), dTo = inside(to, plane, g);
    if (dFrom >= 0) cut[m++] = from;
    if ((dFrom >= 0) !== (dTo >= 0)) {
      // Blend from the end inside, so that the two triangles sharing
      // this edge make the very same vertex.
      cut[m++] = dFrom >= 0 ? newVertex(from, to, dFrom / (dFrom - dTo)) : newVertex(to, from, dTo / (dTo - dFrom));
    }
  }`, `  let previous = polygon[n - 1], dPrevious = inside(previous, plane, g);
  for (let i = 0; i < n; i++) {
    const current = polygon[i], dCurrent = inside(current, plane, g);
    if (dCurrent >= 0) {
      if (dPrevious < 0) cut[m++] = newVertex(current, previous, dCurrent / (dCurrent - dPrevious));
      cut[m++] = current;
    } else if (dPrevious >= 0) {
      cut[m++] = newVertex(previous, current, dPrevious / (dPrevious - dCurrent));
    }
    previous = current;
    dPrevious = dCurrent;
  }`]];
