// Wireframe: triangle edges as line segments clipped to the viewport, the line
// set-up of the raster stage (so it follows whatever stage made the triangles).
#pragma once
#include "pipeline/frame.h"

namespace easel {

// For every drawn triangle, its three edges clipped by Cohen-Sutherland to the
// viewport, into f.lines (x y z per end, pixels and window depth).
void edges_to_lines(Frame& f);

}  // namespace easel
