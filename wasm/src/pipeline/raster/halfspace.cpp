// The half-space rasterizer: a pixel is covered when its centre lies on the inner
// side of all three edges, decided exactly in integers, with the top-left rule for
// centres that fall on an edge. The reference's coverage, bit for bit.
//
// The edge functions, their int64 set-up and the fill rule are in edges.h, which
// the pixel inspector shares.
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "pipeline/raster/edges.h"
#include "pipeline/raster/fragment.h"
#include "pipeline/raster/raster.h"

namespace easel {

namespace {

using raster::Corners;
using raster::Edge;
using raster::nearer;
using raster::PlaneDepth;
using raster::write_fragment;
using raster::write_fragments;

// Pixel i's centre is at i*256 + 128 subpixels. The first centre at or right of a
// (subpixel) coordinate c is ceil((c - 128) / 256) = (c + 127) >> 8, the last one at
// or left of it is floor((c - 128) / 256) = (c - 128) >> 8 (arithmetic shifts floor).
inline int first_centre(int32_t c) { return (c + (kSubpixel / 2 - 1)) >> kSubpixelBits; }
inline int last_centre(int32_t c) { return (c - kSubpixel / 2) >> kSubpixelBits; }

// The pixels to visit, and what every pixel of the triangle shares.
struct Box {
  int minX, maxX, minY, maxY;
  float invArea;             // 1 / |twice the area|, for the barycentrics the shader blends with
  PlaneDepth<double> depth;  // window depth from E1 and E2 (interpolate.h: why double)
};

// One row's centres from x to box.maxX, one at a time, tested against the three
// edges; w0, w1, w2 hold E (plus the fill-rule bias) at x, and `inside` says whether
// the row's span has begun to the left of x.
template <class Int, class S>
uint64_t fill_span(const Framebuffer& t, S& shader, const Edge* e, const Box& box, int row, int x, Int w0, Int w1,
                   Int w2, bool inside) {
  const Int sx0 = Int(e[0].stepX), sx1 = Int(e[1].stepX), sx2 = Int(e[2].stepX);
  const Int bias0 = Int(e[0].bias), bias1 = Int(e[1].bias), bias2 = Int(e[2].bias);
  uint64_t written = 0;
  for (; x <= box.maxX; ++x, w0 += sx0, w1 += sx1, w2 += sx2) {
    if ((w0 | w1 | w2) >= 0) {  // no sign bit set: inside all three edges
      inside = true;
      // Barycentrics in float: E (exact, at most 2^47) rounds to 24 significant
      // bits, a relative error of 6e-8, far below what a colour shows. Depth is
      // worked out from E in double, so that coplanar triangles tie exactly.
      const Int e1 = w1 - bias1, e2 = w2 - bias2;
      glm::vec3 b = glm::vec3(float(w0 - bias0), float(e1), float(e2)) * box.invArea;
      written += write_fragment(t, shader, row + x, box.depth.at(double(e1), double(e2)), b);
    } else if (inside) {
      break;  // a triangle is convex: once a row's span has ended, it has ended
    }
  }
  return written;
}

// The pixel loop: every centre of the box, row by row.
template <class Int, class S>
uint64_t fill(const Framebuffer& t, S& shader, const Edge* e, const Box& box) {
  const Int sy0 = Int(e[0].stepY), sy1 = Int(e[1].stepY), sy2 = Int(e[2].stepY);
  uint64_t written = 0;
  Int r0 = Int(e[0].w), r1 = Int(e[1].w), r2 = Int(e[2].w);  // E at the row's first centre
  // Incremental stepping: E is affine, so moving one pixel adds a constant. Exact in
  // integers, so the thousandth step is as right as the first.
  for (int y = box.minY; y <= box.maxY; ++y, r0 += sy0, r1 += sy1, r2 += sy2)
    written += fill_span<Int>(t, shader, e, box, y * t.width, box.minX, r0, r1, r2, false);
  return written;
}

// The pixel loop four centres at a time, for triangles whose edge functions fit in
// int32: coverage, depth and, for a shader with shade4, colour, each lane doing the
// operations fill does for its pixel, so every pixel gets the bits fill gives it.
// Four centres are tested while all four lie in the box; the last few of a row, one
// at a time. A lane that passes the depth test is written in order, left to right,
// so batched shaders see fragments in fill's order.
// Out of line and with its own copies of the target and the box: inlined, it slowed
// fill for the small triangles, and the copies are locals that no store to the
// picture can alias, so they stay in registers.
template <class S>
__attribute__((noinline)) uint64_t fill4(const Framebuffer& target, S& shader, const Edge* e, const Box& shared) {
  const Framebuffer t = target;
  const Box box = shared;
  const i4 sx[3] = {i4{} + int32_t(e[0].stepX), i4{} + int32_t(e[1].stepX), i4{} + int32_t(e[2].stepX)};
  const i4 bias[3] = {i4{} + int32_t(e[0].bias), i4{} + int32_t(e[1].bias), i4{} + int32_t(e[2].bias)};
  const i4 lane = {0, 1, 2, 3};
  const f4 invArea = splat<f4>(box.invArea);
  uint64_t written = 0;
  int32_t r[3] = {int32_t(e[0].w), int32_t(e[1].w), int32_t(e[2].w)};
  for (int y = box.minY; y <= box.maxY; ++y) {
    const int row = y * t.width;
    i4 w[3] = {r[0] + lane * sx[0], r[1] + lane * sx[1], r[2] + lane * sx[2]};
    bool inside = false;
    int x = box.minX;
    for (; x + 3 <= box.maxX; x += 4) {
      i4 covered = (w[0] | w[1] | w[2]) >= 0;
      if (any_lane(covered)) {
        inside = true;
        const i4 e1 = w[1] - bias[1], e2 = w[2] - bias[2];
        const f4 z = box.depth.at4(e1, e2);
        const int p = row + x;
        if (t.depth) {
          f4 held;
          std::memcpy(&held, t.depth + p, sizeof held);
          covered &= nearer(t, z, held);
          const f4 kept = select_lanes(covered, z, held);
          std::memcpy(t.depth + p, &kept, sizeof kept);
        }
        const Vec3<f4> b = {float_lanes(w[0] - bias[0]) * invArea, float_lanes(e1) * invArea,
                            float_lanes(e2) * invArea};
        written += write_fragments(t, shader, p, covered, b);
      } else if (inside) {
        break;  // convex: the row's span has ended
      }
      for (int i = 0; i < 3; ++i) w[i] += sx[i] * 4;
    }
    if (x + 3 > box.maxX)  // the row's last centres, one at a time
      written += fill_span<int32_t>(t, shader, e, box, row, x, w[0][0], w[1][0], w[2][0], inside);
    for (int i = 0; i < 3; ++i) r[i] += int32_t(e[i].stepY);
  }
  return written;
}

template <class S>
uint64_t draw_triangle(const Frame& f, raster::Band band, S& shader, const uint32_t* v, uint32_t id) {
  const Framebuffer& t = f.target;
  const Corners c = raster::load_corners(f, v);
  const int32_t* X = c.x;
  const int32_t* Y = c.y;

  // Bounding box of the pixel centres the triangle can cover, clipped to the target
  // and the band. Most triangles of a dense mesh span no centre at all: they end
  // here, first. Edge functions are exact integers at any centre, so starting at the
  // band's first row changes no value.
  int minX = std::max(first_centre(std::min({X[0], X[1], X[2]})), 0);
  int maxX = std::min(last_centre(std::max({X[0], X[1], X[2]})), t.width - 1);
  int minY = std::max(first_centre(std::min({Y[0], Y[1], Y[2]})), band.top);
  int maxY = std::min(last_centre(std::max({Y[0], Y[1], Y[2]})), band.bottom - 1);
  if (minX > maxX || minY > maxY) return 0;

  const int64_t area = raster::twice_area(c);
  if (area == 0) return 0;

  // Oriented so that the interior is E > 0 (edges.h).
  const bool positive = area > 0;
  Edge e[3];
  raster::make_edges(c, positive, raster::pixel_centre(minX), raster::pixel_centre(minY), e);
  const int64_t size = positive ? area : -area;
  Box box{minX, maxX, minY, maxY, 1.0f / float(size), raster::plane_depth(f, v, size)};
  shader.triangle(v, id);

  // int32 is exact when the vertices span less than 2^14 subpixels (64 pixels) each
  // way: every |dx|, |dy| < 2^14 and every |p - a| < 2^14 + 2^9 over the box, so
  // |E| < 2^29.1, with room to spare below 2^31.
  const int32_t spanX = std::max({X[0], X[1], X[2]}) - std::min({X[0], X[1], X[2]});
  const int32_t spanY = std::max({Y[0], Y[1], Y[2]}) - std::min({Y[0], Y[1], Y[2]});
  if (spanX < (1 << 14) && spanY < (1 << 14)) {
    // Four at a time pays once a row holds two steps of four, and for a shader that
    // colours four at once; below that, and for the others, one at a time.
    if constexpr (S::kFourAtOnce)
      if (box.maxX - box.minX >= 7) return fill4(t, shader, e, box);
    return fill<int32_t>(t, shader, e, box);
  }
  return fill<int64_t>(t, shader, e, box);
}

}  // namespace

void raster_halfspace(Frame& f) {
  static raster::BandCuts cuts;  // one pipeline, one frame at a time
  raster::draw_triangles(f, cuts, [](const Frame& fr, raster::Band band, auto& shader, const uint32_t* v, uint32_t id) {
    return draw_triangle(fr, band, shader, v, id);
  });
}

}  // namespace easel
