// Wireframe: line segments by DDA. Step the major axis (the one the line covers
// more of) one pixel at a time, and at each step add the slope to the minor axis,
// so a line is drawn with one pixel per column (or row) and no gaps.
//
// The screen stage has already clipped every segment to the viewport (Cohen-
// Sutherland), so endpoints lie in [0, width] x [0, height]; the clamps below only
// guard the last half pixel of rounding at the borders.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "pipeline/raster/raster.h"

namespace easel {

namespace {

constexpr uint32_t kLineColor = 0xffd8e0e8;  // a light warm grey, RGBA8 (R low)

// One line fragment: counted (overdraw view) or written. Wireframe has no z-buffer
// by design (Pipeline::neededStreams): every line shows.
inline bool plot(const Framebuffer& t, int x, int y) {
  if (unsigned(x) >= unsigned(t.width) || unsigned(y) >= unsigned(t.height)) return false;
  const int p = y * t.width + x;
  if (t.overdraw) {
    t.overdraw[p] += t.overdraw[p] != 0xffff;
    return true;
  }
  t.color[p] = kLineColor;
  return true;
}

// Sample the segment where it crosses the centres of the major axis: the columns
// (or rows) i with i + 0.5 in [start, end), the same half-open rule as for
// triangles, so a segment covers as many pixels as it is long along the major axis
// (rounded) and one shorter than half a pixel may cover none. At each centre the
// minor coordinate is floored to pick the pixel it falls in.
uint64_t draw_line(const Framebuffer& t, const float* s) {
  float x0 = s[0], y0 = s[1], x1 = s[3], y1 = s[4];  // s[2], s[5]: depth, which no test reads
  const bool steep = std::fabs(y1 - y0) > std::fabs(x1 - x0);
  if (steep) std::swap(x0, y0), std::swap(x1, y1);  // now x is the major axis
  if (x1 < x0) std::swap(x0, x1), std::swap(y0, y1);
  const float dx = x1 - x0;
  if (dx == 0) return 0;  // a point: no centre is crossed
  const int extent = steep ? t.height : t.width;
  const int i0 = std::max(int(std::ceil(x0 - 0.5f)), 0);
  const int i1 = std::min(int(std::ceil(x1 - 0.5f)), extent);
  if (i0 >= i1) return 0;
  const float dydx = (y1 - y0) / dx;
  float y = y0 + (float(i0) + 0.5f - x0) * dydx;  // the minor axis at the first centre
  uint64_t written = 0;
  for (int i = i0; i < i1; ++i, y += dydx) {
    const int j = int(std::floor(y));
    written += steep ? plot(t, j, i) : plot(t, i, j);
  }
  return written;
}

}  // namespace

void raster_wire(Frame& f) {
  const float* seg = f.lines.data();
  const size_t n = f.lines.size() / 6;
  uint64_t written = 0;
  for (size_t i = 0; i < n; ++i) written += draw_line(f.target, seg + 6 * i);
  f.pixelsWritten += written;
}

}  // namespace easel
