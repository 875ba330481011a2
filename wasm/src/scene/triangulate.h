// Polygons into triangles, by ear clipping, for the OBJ reader: convex or concave,
// of any size, with the winding of the polygon kept.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace easel {

class Triangulator {
 public:
  // Appends the n - 2 triangles of the polygon whose n >= 3 corners are at `xyz`
  // (x y z per corner, in order) to `out`, as corner numbers 0..n-1, three a
  // triangle. A convex polygon gives the fan from corner 0: (0 1 2), (0 2 3), ...
  // A degenerate one (collinear or repeated corners, self-intersecting) still gives
  // n - 2 triangles: ears while there are any, then a fan of what is left.
  void triangulate(const float* xyz, size_t n, std::vector<uint32_t>& out);

 private:
  struct Point {
    double x, y;
  };
  void link(size_t n);
  bool project(const float* xyz, size_t n);
  double turn(uint32_t a, uint32_t b, uint32_t c) const;
  void classify(uint32_t i);
  bool inside(uint32_t p, uint32_t a, uint32_t b, uint32_t c) const;
  bool is_ear(uint32_t i) const;
  void clip(uint32_t i, std::vector<uint32_t>& out);
  void fan(uint32_t first, std::vector<uint32_t>& out) const;

  // Kept between polygons, so a file of them allocates only for its largest.
  std::vector<Point> points_;
  std::vector<uint32_t> prev_, next_;
  std::vector<bool> convex_;
  double orientation_ = 1;  // +1 or -1: the sign of a convex corner's turn
  size_t left_ = 0;         // corners not clipped yet
  size_t not_convex_ = 0;   // of those, how many are reflex or flat
};

}  // namespace easel
