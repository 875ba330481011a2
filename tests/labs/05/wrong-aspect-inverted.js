// x scaled by f times the aspect instead of f over it: a wide
// framebuffer squeezes the picture across where it should widen it.
export const changes = [['f / aspect, 0, 0, 0,', 'f * aspect, 0, 0, 0,']];
