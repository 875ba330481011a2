// Tested but never written: every surface is compared with the cleared far plane
// and passes, so the one drawn last wins.
export const changes = [['        depth[p] = z;\n', '']];
