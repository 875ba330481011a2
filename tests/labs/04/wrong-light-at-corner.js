// Each face lit at its first corner instead of its centre: point lights and the
// highlight land in the wrong place.
export const changes = [['for (let k = 0; k < 3; k++) centre[k] = (a[k] + b[k] + c[k]) / 3;', 'for (let k = 0; k < 3; k++) centre[k] = a[k];']];
