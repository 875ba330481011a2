// Edge functions in float, in the textbook form A x + B y + C, as a shader or C++
// float would work them out: C = ax by - ay bx is large, each step rounds to 24
// bits, and a centre a hair from an edge lands on the wrong side.
export const changes = [[
  'return (bx - ax) * (py - ay) - (by - ay) * (px - ax);',
  'return f32(f32(f32(f32(ay - by) * px) + f32(f32(bx - ax) * py)) + f32(f32(ax * by) - f32(ay * bx)));',
]];
