// The half-space rasterizer's edge functions and fill rule, in one place for the
// rasterizer (halfspace.cpp) and the pixel inspector (pipeline/inspect.cpp), so that
// the inspector decides a pixel by the very integers the rasterizer does.
//
// Why integers: vertices arrive snapped to 1/256 pixel (24.8 fixed point) and pixel
// centres sit at 128/256 past each integer, so every edge function value is an exact
// integer. There is no rounding at all in deciding coverage; two triangles that share
// an edge evaluate the same function with opposite sign, so each pixel along it goes
// to exactly one of them.
#pragma once
#include <cstdint>

#include "pipeline/frame.h"
#include "pipeline/raster/interpolate.h"
#include "pipeline/raster/raster.h"

namespace easel {
namespace raster {

// The edge function of the directed edge a -> b at point p (all in subpixels):
//   E(p) = (b - a) x (p - a) = (bx - ax)(py - ay) - (by - ay)(px - ax).
// It is twice the signed area of (a, b, p): zero on the edge's line, and of one sign
// on each side. With y pointing down, E > 0 on the right of the edge as it is drawn
// on screen (for a -> b going right, "right" is below: E = dx * (py - ay) > 0).
//
// Why int64: inside the guard band a coordinate difference needs up to 23 bits
// (|x| < 2^14 pixels = 2^22 subpixels, and a difference doubles that), so a product
// needs 46 bits and the sum 47. int32 would overflow for triangles only ~180 pixels
// across. Edges are set up in int64 always; the rasterizer's pixel loop runs in int32
// when the triangle is small enough for that to be exact, which most are.
struct Edge {
  int64_t w;             // E at the current pixel centre, plus the fill-rule bias
  int64_t stepX, stepY;  // change of E one pixel right, one pixel down
  int64_t bias;          // 0 or -1, taken off again for the barycentric
};

// Top-left rule. After orientation (below) the interior is where E > 0 for all three
// edges. A pixel centre exactly on an edge (E == 0) is inside only if the edge is a
// top edge or a left edge:
//   top:  exactly horizontal with the third vertex below it. Interior below means
//         E = dx * (py - ay) > 0 for py > ay, so dx > 0: ay == by and bx > ax.
//   left: the interior is to its right as the edge runs, and on the left side of a
//         triangle that happens when the edge runs upwards: by < ay.
// Bias: covered iff E + bias >= 0, with bias 0 on a top-left edge (accept E == 0)
// and -1 otherwise (E is an integer, so E - 1 >= 0 is E > 0). Then one sign test
// of (w0 | w1 | w2) decides a pixel.
inline bool top_edge(int32_t ax, int32_t ay, int32_t bx, int32_t by) { return ay == by && bx > ax; }
inline bool left_edge(int32_t ay, int32_t by) { return by < ay; }
inline int64_t fill_bias(int32_t ax, int32_t ay, int32_t bx, int32_t by) {
  return (top_edge(ax, ay, bx, by) || left_edge(ay, by)) ? 0 : -1;
}

inline Edge make_edge(int32_t ax, int32_t ay, int32_t bx, int32_t by, int64_t px, int64_t py) {
  int64_t dx = int64_t(bx) - ax, dy = int64_t(by) - ay;
  int64_t bias = fill_bias(ax, ay, bx, by);
  return {dx * (py - ay) - dy * (px - ax) + bias, -dy * kSubpixel, dx * kSubpixel, bias};
}

// A drawn triangle's three corners in subpixels, from the screen stage's 24.8 stream.
struct Corners {
  int32_t x[3], y[3];
};
inline Corners load_corners(const Frame& f, const uint32_t* v) {
  const int32_t* xy = f.screenXY.data();
  return {{xy[2 * v[0]], xy[2 * v[1]], xy[2 * v[2]]}, {xy[2 * v[0] + 1], xy[2 * v[1] + 1], xy[2 * v[2] + 1]}};
}

// Twice the signed area, E of edge 0 -> 1 at vertex 2. Zero: a line or a point,
// which covers no pixel centre in any consistent rule, and is not drawn.
inline int64_t twice_area(const Corners& c) {
  return (int64_t(c.x[1]) - c.x[0]) * (int64_t(c.y[2]) - c.y[0]) -
         (int64_t(c.y[1]) - c.y[0]) * (int64_t(c.x[2]) - c.x[0]);
}

// Orientation. Culling is the view stage's; what reaches the raster may wind either
// way (a positive area is clockwise as seen on screen, because y points down).
// Edge i is the one opposite vertex i. For a negative area every edge runs the other
// way round (the same as swapping vertices 1 and 2), so the interior is always
// E > 0 and E_i(vertex i) = |area|: then b_i = E_i / |area| is vertex i's
// barycentric in the order the shader loaded, whichever the winding.
// Edge i runs from corner edge_start(i) to corner edge_end(i).
inline int edge_start(bool positive, int i) { return positive ? (i + 1) % 3 : (i + 2) % 3; }
inline int edge_end(bool positive, int i) { return positive ? (i + 2) % 3 : (i + 1) % 3; }

// The three oriented edges at the pixel centre (px, py), in subpixels.
inline void make_edges(const Corners& c, bool positive, int64_t px, int64_t py, Edge* e) {
  for (int i = 0; i < 3; ++i) {
    const int a = edge_start(positive, i), b = edge_end(positive, i);
    e[i] = make_edge(c.x[a], c.y[a], c.x[b], c.y[b], px, py);
  }
}

// Window depth across the triangle from E1 and E2, with size = |twice the area|
// (interpolate.h: why double).
inline PlaneDepth<double> plane_depth(const Frame& f, const uint32_t* v, int64_t size) {
  return PlaneDepth<double>(glm::vec3(f.screenZ[v[0]], f.screenZ[v[1]], f.screenZ[v[2]]), double(size));
}

// The centre of pixel i, in subpixels: i*256 + 128.
inline int64_t pixel_centre(int i) { return int64_t(i) * kSubpixel + kSubpixel / 2; }

}  // namespace raster
}  // namespace easel
