// The near plane taken at z = 0 in clip space, Direct3D's convention, where
// this pipeline's (OpenGL's) volume runs from z = -w: the triangles are cut
// short of the near plane, and what lies just beyond it goes missing.
export const changes = [[`    case NEAR: return z + w;`, `    case NEAR: return z;`]];
