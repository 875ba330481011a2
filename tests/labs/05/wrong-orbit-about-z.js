// The orbit of a z-up textbook: azimuth about z, elevation towards z,
// so a drag across swings the eye over the target instead of round it.
export const changes = [
  ['let azimuth = Math.atan2(d[0], d[2]);', 'let azimuth = Math.atan2(d[0], d[1]);'],
  ['let elevation = Math.asin(d[1] / distance);', 'let elevation = Math.asin(d[2] / distance);'],
  [`      target[1] + distance * Math.sin(elevation),
      target[2] + level * Math.cos(azimuth),`, `      target[1] + level * Math.cos(azimuth),
      target[2] + distance * Math.sin(elevation),`],
];
