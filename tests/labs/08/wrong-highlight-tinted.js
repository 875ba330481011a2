// The highlight multiplied by the albedo like the diffuse term: a shiny
// surface's highlight takes the surface's colour instead of the light's,
// and comes out dimmer.
export const changes = [[`(diffuse * nl * albedo[k] + highlight)`, `(diffuse * nl + highlight) * albedo[k]`]];
