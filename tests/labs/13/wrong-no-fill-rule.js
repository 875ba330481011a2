// The biases dropped to save three additions a pixel: a centre on a shared
// edge goes to both triangles, and the z-buffer gives it to the nearer one.
export const changes = [['if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;', 'if (e0 < 0 || e1 < 0 || e2 < 0) continue;']];
