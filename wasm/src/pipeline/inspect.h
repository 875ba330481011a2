// The pixel inspector: the story of one pixel in the frame last drawn, told from
// the frame's own streams (docs/design.md, The pixel inspector).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/frame.h"

namespace easel {

// Pixel (x, y), row 0 at the top, of the frame `f` last drew with the half-space
// raster, as JSON: which drawn triangle won it and why every other one that covers
// its centre lost, the winner's edge functions and corners in every space, the
// vertices clipping made for it with their t, the interpolation and the shading,
// and its corners' stream entries stage by stage. The caller checks that (x, y)
// lies in the picture and that the frame drew triangles (api.cpp).
std::string inspect_pixel(const Frame& f, int x, int y);

// A vertex the screen stage's clipping made: in + t (out - in) in every stream,
// where the edge from `in` (inside) to `out` crosses `plane` (near, far, left,
// right, bottom, top: 0 to 5), while it clipped list triangle `triangle`.
struct ClipVertex {
  uint32_t vertex, in, out, triangle, plane;
  double t;
};
struct ClipRecord {
  std::vector<ClipVertex> vertices;  // in the order made, vertex by vertex
  uint32_t triangle = 0;             // the list triangle being clipped
};

// The screen stage as stage_screen runs it, noting every vertex clipping makes
// in `made` (screen.cpp). Only the inspector runs it; stage_screen notes nothing.
void stage_screen_recording(Frame& f, ClipRecord& made);

}  // namespace easel
