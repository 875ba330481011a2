// Culling whatever frame.cull says: with culling off the back faces are still
// dropped, and a mesh that is not closed shows holes where its insides should be.
export const changes = [['if (frame.cull && !facesTheEye(a, b, c, frame.camera.projection)) continue;', 'if (!facesTheEye(a, b, c, frame.camera.projection)) continue;']];
