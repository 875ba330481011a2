// The scanline rasterizer, as the paper's assignment A6 teaches it: sort the
// vertices by y, walk the left and right edges down one scanline at a time adding
// dx/dy (a DDA, "digital differential analyser"), and fill the span between them.
// Floating point throughout, the way one first writes it.
//
// Sampling follows the same rule as the exact rasterizer: a scanline is drawn when
// its centre y + 0.5 lies in [y_top, y_bottom), a pixel when its centre x + 0.5 lies
// in [x_left, x_right). Half-open intervals: the first row is ceil(y_top - 0.5), the
// row after the last is ceil(y_bottom - 0.5), the same for columns. In exact
// arithmetic that *is* the top-left rule. Where this one differs from it:
//   - dx/dy is rounded to float, and x drifts by a rounding per step. A centre
//     within ~1e-5 pixel of an edge can land on the wrong side of it.
//   - Two triangles agree on a shared edge only if they compute the very same x for
//     it on every row. Here they do (each edge starts from its own upper vertex and
//     takes the same steps), which is why the overdraw view stays calm on a mesh;
//     start an edge from the triangle's top instead, or split the triangle at the
//     middle vertex by computing a new vertex, and the seams light up.
//   - Barycentrics (for depth and attributes) step along the span in float too.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "pipeline/raster/fragment.h"
#include "pipeline/raster/raster.h"

namespace easel {

namespace {

using raster::PlaneDepth;
using raster::write_fragment;

// One edge's x on the current scanline, and how much it moves per scanline.
struct EdgeDda {
  float x, dxdy;
  void step() { x += dxdy; }
};

// Start edge a -> b (a above b) at scanline `row`, whose centre is row + 0.5.
inline EdgeDda edge_at(glm::vec2 a, glm::vec2 b, int row) {
  float dxdy = (b.x - a.x) / (b.y - a.y);
  return {a.x + (float(row) + 0.5f - a.y) * dxdy, dxdy};
}

// First scanline (or column) whose centre is at or after c.
inline int first_centre(float c) { return int(std::ceil(c - 0.5f)); }

template <class S>
uint64_t draw_triangle(const Frame& f, raster::Band band, S& shader, const uint32_t* v, uint32_t id) {
  const Framebuffer& t = f.target;
  const int32_t* xy = f.screenXY.data();
  glm::vec2 p[3];
  for (int i = 0; i < 3; ++i) {
    // 24.8 fixed point to float pixels: exact, a float holds 24 bits and the guard
    // band needs 15 + 8 of them.
    p[i] = glm::vec2(float(xy[2 * v[i]]), float(xy[2 * v[i] + 1])) * (1.0f / kSubpixel);
  }
  // Depth from vertex 0 (interpolate.h), in float like the rest: a constant depth is
  // exact, so coplanar faces parallel to the screen tie and the first drawn keeps
  // them; on a tilted plane b1 and b2, stepped in float, carry an ulp or two of their
  // own, and coplanar triangles may still fight there.
  const PlaneDepth<float> depth(glm::vec3(f.screenZ[v[0]], f.screenZ[v[1]], f.screenZ[v[2]]), 1.0f);
  float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
  if (area == 0) return 0;  // a line or a point: no pixels

  // The barycentrics of v1 and v2 are affine functions of the pixel position, zero
  // at v0; their gradients, from the edge functions divided by the area:
  //   b1 = ((y2 - y0)(x - x0) + (x0 - x2)(y - y0)) / area, b2 likewise from edge 0 -> 1.
  const glm::vec2 g1 = glm::vec2(p[2].y - p[0].y, p[0].x - p[2].x) / area;
  const glm::vec2 g2 = glm::vec2(p[0].y - p[1].y, p[1].x - p[0].x) / area;

  // Sort by y: a on top, m in the middle, c at the bottom (y points down).
  int o[3] = {0, 1, 2};
  if (p[o[1]].y < p[o[0]].y) std::swap(o[0], o[1]);
  if (p[o[2]].y < p[o[1]].y) std::swap(o[1], o[2]);
  if (p[o[1]].y < p[o[0]].y) std::swap(o[0], o[1]);
  const glm::vec2 a = p[o[0]], m = p[o[1]], c = p[o[2]];
  // Is m right of the long edge a -> c? Sign of (m - a) x (c - a), with c.y > a.y.
  const bool midRight = (m.x - a.x) * (c.y - a.y) - (m.y - a.y) * (c.x - a.x) > 0;

  const int rowTop = std::max(first_centre(a.y), 0);
  const int rowMid = std::min(std::max(first_centre(m.y), rowTop), t.height);
  const int rowEnd = std::min(first_centre(c.y), t.height);
  if (rowTop >= rowEnd || rowEnd <= band.top || rowTop >= band.bottom) return 0;
  shader.triangle(v, id);

  uint64_t written = 0;
  auto span = [&](int y, float xl, float xr) {
    const int x0 = std::max(first_centre(xl), 0), x1 = std::min(first_centre(xr), t.width);
    if (x0 >= x1) return;
    glm::vec2 q = glm::vec2(float(x0) + 0.5f, float(y) + 0.5f) - p[0];
    float b1 = glm::dot(g1, q), b2 = glm::dot(g2, q);
    for (int x = x0, pix = y * t.width + x0; x < x1; ++x, ++pix) {
      glm::vec3 b(1.0f - b1 - b2, b1, b2);
      // b1 and b2, stepped in float, can land a hair outside the triangle at its
      // edges, and the depth with them past its corners' (0 for a corner on the near
      // plane): kept in the z-buffer's [0, 1], as a GPU keeps depth in its range.
      written += write_fragment(t, shader, pix, std::clamp(depth.at(b1, b2), 0.0f, 1.0f), b);
      b1 += g1.x, b2 += g2.x;  // one pixel right
    }
  };
  // The long edge runs the whole height; the short side changes edge at m. Each
  // edge starts at the triangle's first row and steps from there, in every band:
  // x after k float steps is not x computed at row k, and each row must get the x
  // one thread gives it. Rows above the band are stepped through, not drawn.
  EdgeDda lng = edge_at(a, c, rowTop);
  auto half = [&](int y0, int y1, glm::vec2 from, glm::vec2 to) {
    if (y0 >= y1) return;  // also keeps dx/dy of a horizontal edge from being computed
    EdgeDda shrt = edge_at(from, to, y0);
    for (int y = y0; y < y1; ++y, lng.step(), shrt.step()) {
      if (y < band.top) continue;
      if (midRight) span(y, lng.x, shrt.x);
      else span(y, shrt.x, lng.x);
    }
  };
  const int last = std::min(rowEnd, band.bottom);
  half(rowTop, std::min(rowMid, last), a, m);
  half(rowMid, last, m, c);
  return written;
}

}  // namespace

void raster_dda(Frame& f) {
  static raster::BandCuts cuts;  // one pipeline, one frame at a time
  raster::draw_triangles(f, cuts, [](const Frame& fr, raster::Band band, auto& shader, const uint32_t* v, uint32_t id) {
    return draw_triangle(fr, band, shader, v, id);
  });
}

}  // namespace easel
