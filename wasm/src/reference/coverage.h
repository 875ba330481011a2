// Exact coverage for the reference renderer: which pixel centres a snapped
// triangle covers, decided in integers with no rounding at all.
//
// Vertices are integers in 1/256 pixel (snapped, within 2^48 subpixels of the
// screen: clip.cpp), pixel centres sit at 256 * i + 128, so the edge function
//   E(p) = (bx - ax)(py - ay) - (by - ay)(px - ax)
// is an integer. Each factor is below 2^50 and E below 2^101: __int128 holds it
// exactly, with room to spare. That is why the reference needs no tight guard band.
//
// The tie rule, written as a nudge: a centre on an edge counts as inside when the
// point (x + d, y + d^2), for an infinitesimal d > 0, is strictly inside. That is
// the top-left rule (y points down): moving right enters through a left edge,
// moving down enters through a top edge; right and bottom edges push it out.
// Two triangles sharing an edge see E with opposite signs, so each centre on it
// goes to exactly one of them.
#pragma once
#include <algorithm>
#include <cstdint>

namespace easel {
namespace reference {

using Wide = __int128;

constexpr int64_t kSub = 256;

// floor(a / b) for b > 0, also for negative a.
inline int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

struct Edges {
  Wide e0[3];  // oriented E_i at the first centre of the box (inside: E >= 0)
  Wide stepX[3], stepY[3];
  bool tieIn[3];  // does a centre exactly on edge i count (a top or left edge)?
  Wide area;      // twice the area, made positive
  int minX, maxX, minY, maxY;
};

// Edge i is opposite vertex i, running from vertex i+1 to i+2. Oriented by the
// sign of the area, E_i is vertex i's barycentric times the area. False when the
// triangle has no area or no centre of the target can be inside it.
inline bool setup_edges(const int64_t* X, const int64_t* Y, int W, int H, Edges& g) {
  const Wide area = Wide(X[1] - X[0]) * (Y[2] - Y[0]) - Wide(Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return false;  // a line or a point: no centre is strictly inside
  const int s = area > 0 ? 1 : -1;
  // First centre at or after c: ceil((c - 128) / 256); last at or before: floor.
  auto first = [](int64_t c) { return floor_div(c - kSub / 2 + kSub - 1, kSub); };
  auto last = [](int64_t c) { return floor_div(c - kSub / 2, kSub); };
  const int64_t x0 = std::max<int64_t>(first(std::min({X[0], X[1], X[2]})), 0);
  const int64_t x1 = std::min<int64_t>(last(std::max({X[0], X[1], X[2]})), W - 1);
  const int64_t y0 = std::max<int64_t>(first(std::min({Y[0], Y[1], Y[2]})), 0);
  const int64_t y1 = std::min<int64_t>(last(std::max({Y[0], Y[1], Y[2]})), H - 1);
  if (x0 > x1 || y0 > y1) return false;
  g.minX = int(x0), g.maxX = int(x1), g.minY = int(y0), g.maxY = int(y1);
  g.area = s * area;
  const int64_t px = x0 * kSub + kSub / 2, py = y0 * kSub + kSub / 2;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int64_t dx = s * (X[b] - X[a]), dy = s * (Y[b] - Y[a]);  // the oriented direction
    g.e0[i] = Wide(dx) * (py - Y[a]) - Wide(dy) * (px - X[a]);
    g.stepX[i] = -Wide(dy) * kSub;
    g.stepY[i] = Wide(dx) * kSub;
    // E(x + d, y + d^2) = E - dy d + dx d^2: with E = 0 its sign is that of -dy,
    // or of dx when the edge is horizontal.
    g.tieIn[i] = dy < 0 || (dy == 0 && dx > 0);
  }
  return true;
}

inline bool inside(const Wide* e, const bool* tieIn) {
  for (int i = 0; i < 3; ++i)
    if (e[i] < 0 || (e[i] == 0 && !tieIn[i])) return false;
  return true;
}

// fn(x, y, e) for every covered centre, e = the three oriented edge values there
// (each >= 0, summing to g.area). Stepping adds exact integers, so the last
// centre is as exact as the first.
template <class Fn>
void for_each_covered(const Edges& g, Fn&& fn) {
  Wide row[3] = {g.e0[0], g.e0[1], g.e0[2]};
  for (int y = g.minY; y <= g.maxY; ++y) {
    Wide e[3] = {row[0], row[1], row[2]};
    bool entered = false;
    for (int x = g.minX; x <= g.maxX; ++x) {
      if (inside(e, g.tieIn)) {
        entered = true;
        fn(x, y, e);
      } else if (entered) {
        break;  // a triangle is convex: the row's span has ended
      }
      for (int i = 0; i < 3; ++i) e[i] += g.stepX[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += g.stepY[i];
  }
}

}  // namespace reference
}  // namespace easel
