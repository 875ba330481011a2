// The helpers tab's starter: the vector and matrix helpers every page's stages may
// import as './helpers.js'. Apart from the demo's stage starters (starters.ts), so
// that a page without those, the labs', does not carry them in its code.
import helpers from './starters/helpers.js?raw';

export const HELPERS: string = helpers;
