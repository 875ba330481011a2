// The bottom row's -1 written +1: w = z, which is negative in front of the eye,
// so the divide turns every point round through the middle of the view.
export const changes = [['0, 0, (far + near) / depth, -1,', '0, 0, (far + near) / depth, 1,']];
