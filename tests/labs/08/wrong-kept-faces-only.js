// Only the faces that survived culling add to the normals: along the
// silhouette a vertex loses the faces turned away from the eye.
export const changes = [[`  for (let t = 0; t < frame.triangleCount; t++) {
    corners(frame, t);
    for (let k = 0; k < 3; k++) {`, `  for (const t of frame.visible) {
    corners(frame, t);
    for (let k = 0; k < 3; k++) {`]];
