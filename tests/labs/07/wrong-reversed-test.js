// The depth test the wrong way round: the farthest surface wins.
export const changes = [['if (!(z < depth[p])) continue;', 'if (!(z > depth[p])) continue;']];
