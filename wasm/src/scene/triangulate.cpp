// Ear clipping (Meisters' two-ears theorem: every simple polygon with more than
// three corners has a corner whose triangle with its two neighbours lies inside it;
// cutting that "ear" off leaves a simple polygon one corner smaller).
#include "scene/triangulate.h"

#include <cmath>

namespace easel {

void Triangulator::triangulate(const float* xyz, size_t n, std::vector<uint32_t>& out) {
  link(n);
  uint32_t ear = 1;  // tried first: (0 1 2), so a convex polygon gives the fan from corner 0
  if (n > 3 && project(xyz, n)) {
    // A whole turn of the ring with no ear: what is left is degenerate.
    for (size_t tried = 0; left_ > 3 && tried < left_;) {
      if (is_ear(ear)) {
        const uint32_t after = next_[ear];
        clip(ear, out);
        ear = after;
        tried = 0;
      } else {
        ear = next_[ear];
        ++tried;
      }
    }
  }
  fan(prev_[ear], out);  // the last triangle, or the rest of a degenerate polygon
}

// The corners as a ring, each linked to its neighbours; clipping unlinks one.
void Triangulator::link(size_t n) {
  prev_.resize(n);
  next_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    prev_[i] = uint32_t((i + n - 1) % n);
    next_[i] = uint32_t((i + 1) % n);
  }
  left_ = n;
}

// The polygon in 2D: Newell's normal, in double, has as components twice the
// polygon's signed area projected on each axis plane (exact for a planar polygon, a
// best fit for one that is not). Dropping the axis of the largest component gives
// the projection that shrinks the polygon least, and it needs no arithmetic: the 2D
// points are the file's own floats. Taking the other two axes in cyclic order
// (y z, z x or x y) makes that component's sign the polygon's winding in 2D.
// False when the normal is zero: the polygon has no area and no plane.
bool Triangulator::project(const float* xyz, size_t n) {
  double normal[3] = {0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const float* p = xyz + 3 * i;
    const float* q = xyz + 3 * next_[i];
    for (int k = 0; k < 3; ++k) {
      const int u = (k + 1) % 3, v = (k + 2) % 3;
      normal[k] += (double(p[u]) - q[u]) * (double(p[v]) + q[v]);
    }
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(normal[k]) > std::fabs(normal[axis])) axis = k;
  if (normal[axis] == 0) return false;
  orientation_ = normal[axis] > 0 ? 1 : -1;
  points_.resize(n);
  for (size_t i = 0; i < n; ++i) points_[i] = {xyz[3 * i + (axis + 1) % 3], xyz[3 * i + (axis + 2) % 3]};
  convex_.assign(n, true);
  not_convex_ = 0;
  for (uint32_t i = 0; i < n; ++i) classify(i);
  return true;
}

// Twice the signed area of the triangle a b c, positive when it turns the way the
// polygon winds. A difference of two float coordinates is exact in double, so only
// the two products and their difference round: the sign is wrong only for corners
// collinear to about 1e-16 of their size, where either answer makes a sliver.
double Triangulator::turn(uint32_t a, uint32_t b, uint32_t c) const {
  const Point &p = points_[a], &q = points_[b], &r = points_[c];
  return orientation_ * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
}

// Whether corner i turns the polygon's way (convex), and the count of those that do not.
void Triangulator::classify(uint32_t i) {
  const bool convex = turn(prev_[i], i, next_[i]) > 0;
  not_convex_ += convex_[i] && !convex;
  not_convex_ -= !convex_[i] && convex;
  convex_[i] = convex;
}

// Corner p inside the triangle a b c or on its edges. A corner at the same place as
// one of the three (a repeated point) does not count: it cannot be inside an ear.
bool Triangulator::inside(uint32_t p, uint32_t a, uint32_t b, uint32_t c) const {
  for (uint32_t k : {a, b, c})
    if (points_[p].x == points_[k].x && points_[p].y == points_[k].y) return false;
  return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
}

// Corner i is an ear when it is convex and no other corner lies in its triangle.
// Only corners that are not convex need testing: if a convex corner of a simple
// polygon lies in the triangle, so does a reflex one. With none left, every
// convex corner is an ear.
bool Triangulator::is_ear(uint32_t i) const {
  if (!convex_[i]) return false;
  if (not_convex_ == 0) return true;
  const uint32_t a = prev_[i], c = next_[i];
  for (uint32_t p = next_[c]; p != a; p = next_[p])
    if (!convex_[p] && inside(p, a, i, c)) return false;
  return true;
}

// Cuts the ear at i off: its triangle, in the polygon's order, goes to `out`.
void Triangulator::clip(uint32_t i, std::vector<uint32_t>& out) {
  const uint32_t a = prev_[i], c = next_[i];
  out.insert(out.end(), {a, i, c});
  next_[a] = c;
  prev_[c] = a;
  --left_;
  classify(a);
  classify(c);
}

// The corners left, fanned from `first`, in the polygon's order.
void Triangulator::fan(uint32_t first, std::vector<uint32_t>& out) const {
  for (uint32_t j = next_[first]; next_[j] != first; j = next_[j]) out.insert(out.end(), {first, j, next_[j]});
}

}  // namespace easel
