// The normals turned but the tangents left as they were: bump mapping tilts each
// normal along a tangent that no longer lies in the surface, and the bumps'
// light and shade slide about as the cubes turn.
export const changes = [['    turn(frame.tangents, W, first, end);\n', '']];
