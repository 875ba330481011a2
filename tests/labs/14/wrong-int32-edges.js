// Edge functions in 32-bit integers (Math.imul, as C's int would): right on the
// screen, where the products stay below 2^31, and wrapped round for corners
// thousands of pixels out.
export const changes = [[
  'return (bx - ax) * (py - ay) - (by - ay) * (px - ax);',
  'return Math.imul(bx - ax, py - ay) - Math.imul(by - ay, px - ax);',
]];
