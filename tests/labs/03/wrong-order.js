// Translated first, then rotated (R T): the rotation swings the translation around too.
export const changes = [['return multiply(translation(translate[0], translate[1], translate[2]), R);', 'return multiply(R, translation(translate[0], translate[1], translate[2]));']];
