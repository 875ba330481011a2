// Culling with the wrong winding: the faces turned towards the eye are dropped,
// and the insides of the cubes drawn.
export const changes = [['  return dot(n, a) < 0;', '  return dot(n, a) > 0;']];
