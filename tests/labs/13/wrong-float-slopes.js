// The depth's two slopes per triangle rounded to float, as the depth buffer holds
// floats: each triangle's depth is then off its plane by its own rounding, and
// where a triangle lies on the plane of one drawn before it, it wins every pixel
// where its rounding comes out nearer (z-fighting).
export const changes = [[
  'const dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;',
  'const dzb = f32((frame.screenZ[b] - za) / area), dzc = f32((frame.screenZ[c] - za) / area);',
]];
