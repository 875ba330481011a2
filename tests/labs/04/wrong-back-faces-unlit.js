// The face's normal never turned towards the eye: with culling on every kept face
// faces the eye anyway, but with culling off the faces seen from behind are lit
// from their far side and come out black.
export const changes = [['    if (!facesTheEye(a, b, c, frame.camera.projection)) for (let k = 0; k < 3; k++) normal[k] = -normal[k];\n', '']];
