// The rotations applied z first, then y, then x: R = Rx Ry Rz instead of Rz Ry Rx.
export const changes = [['multiply(rotationZ(rotate[2]), multiply(rotationY(rotate[1]), rotationX(rotate[0])))', 'multiply(rotationX(rotate[0]), multiply(rotationY(rotate[1]), rotationZ(rotate[2])))']];
