// At a pole every quad made into two triangles: the one whose two corners are
// the pole's single vertex is kept, a sliver with no area round every pole,
// apex and cap centre, which the rasterizer draws as nothing.
export const changes = [['      if (c !== d) addTriangle(mesh, a, c, d);', '      addTriangle(mesh, a, c, d);']];
