// The azimuth turned forward with the mouse: the scene turns against
// the drag, and every move lands on the far side of where it should.
export const changes = [['azimuth -= dx * 0.5 * DEG;', 'azimuth += dx * 0.5 * DEG;']];
