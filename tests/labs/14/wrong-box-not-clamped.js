// The box of centres not clamped at the framebuffer's right and bottom sides: a
// row past the right side runs on into the next one.
export const changes = [[
  'maxX = Math.min(width - 1, lastCentre(Math.max(ax, bx, cx)));',
  'maxX = lastCentre(Math.max(ax, bx, cx));',
]];
