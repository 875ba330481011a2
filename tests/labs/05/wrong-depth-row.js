// The depth row's last entry without its factor 2: 2 f n / (n - f) written
// f n / (n - f). The near plane no longer lands on z/w = -1 nor the far one on
// +1, so depths near the eye leave 0..1 and the z-buffer sorts them wrongly.
export const changes = [['0, 0, (2 * far * near) / depth, 0,', '0, 0, (far * near) / depth, 0,']];
