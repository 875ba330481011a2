// Wireframe: triangle edges as line segments clipped to the viewport.
#pragma once
#include "pipeline/frame.h"

namespace easel {

// For every drawn triangle, its three edges clipped by Cohen-Sutherland to the
// viewport, into f.lines (x y z per end, pixels and window depth).
void edges_to_lines(Frame& f);

}  // namespace easel
