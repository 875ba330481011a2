// Nearer or as near: on a tie the surface drawn later wins, and coplanar faces
// take each other's pixels (z-fighting, here decided the wrong way every time).
export const changes = [['if (!(z < depth[p])) continue;', 'if (!(z <= depth[p])) continue;']];
