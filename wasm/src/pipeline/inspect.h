// The pixel inspector: the story of one pixel in the frame last drawn, told from
// the frame's own streams (docs/design.md, The pixel inspector).
#pragma once
#include <string>

#include "pipeline/frame.h"

namespace easel {

// Pixel (x, y), row 0 at the top, of the frame `f` last drew with the half-space
// raster, as JSON: which drawn triangle won it and why every other one that covers
// its centre lost, the winner's edge functions and corners in every space, the
// interpolation and the shading. The caller checks that (x, y) lies in the picture
// and that the frame drew triangles (api.cpp).
std::string inspect_pixel(const Frame& f, int x, int y);

}  // namespace easel
