// Cohen-Sutherland line clipping (the paper's A9): each end gets a 4-bit code of
// the viewport sides it lies beyond. Both codes zero: inside. Codes sharing a bit:
// both ends beyond one side, nothing to draw. Otherwise move an outside end to the
// side it is beyond and look again; each move clears a bit, so it ends.
#include "pipeline/lines.h"

#include "pipeline/raster/raster.h"

namespace easel {

namespace {

enum : int { kLeftSide = 1, kRightSide = 2, kAbove = 4, kBelow = 8 };

struct Box {
  float x0, y0, x1, y1;
};

int side_code(float x, float y, const Box& b) {
  return (x < b.x0 ? kLeftSide : x > b.x1 ? kRightSide : 0) | (y < b.y0 ? kAbove : y > b.y1 ? kBelow : 0);
}

// Clips the segment p-q (x y z each) in place; false when nothing is left.
bool cohen_sutherland(float* p, float* q, const Box& b) {
  int cp = side_code(p[0], p[1], b), cq = side_code(q[0], q[1], b);
  while (cp | cq) {
    if (cp & cq) return false;
    const bool moveP = cp != 0;
    float* e = moveP ? p : q;
    const int code = moveP ? cp : cq;
    float t;  // where along p-q the boundary is crossed
    if (code & (kLeftSide | kRightSide)) t = ((code & kLeftSide ? b.x0 : b.x1) - p[0]) / (q[0] - p[0]);
    else t = ((code & kAbove ? b.y0 : b.y1) - p[1]) / (q[1] - p[1]);
    float moved[3];
    for (int k = 0; k < 3; ++k) moved[k] = p[k] + t * (q[k] - p[k]);
    // Land exactly on the boundary, so rounding cannot leave the bit set.
    if (code & (kLeftSide | kRightSide)) moved[0] = code & kLeftSide ? b.x0 : b.x1;
    else moved[1] = code & kAbove ? b.y0 : b.y1;
    for (int k = 0; k < 3; ++k) e[k] = moved[k];
    (moveP ? cp : cq) = side_code(e[0], e[1], b);
  }
  return true;
}

void screen_point(const Frame& f, uint32_t v, float* out) {
  out[0] = float(f.screenXY[2 * v]) / kSubpixel;
  out[1] = float(f.screenXY[2 * v + 1]) / kSubpixel;
  out[2] = f.screenZ[v];
}

}  // namespace

void edges_to_lines(Frame& f) {
  // Pixel centres run from 0.5 to size - 0.5; a line is drawn through centres.
  const Box box{0.5f, 0.5f, f.target.width - 0.5f, f.target.height - 0.5f};
  f.lines.clear();
  for (size_t t = 0; t < f.drawTris.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      float seg[6];
      screen_point(f, f.drawTris[t + e], seg);
      screen_point(f, f.drawTris[t + (e + 1) % 3], seg + 3);
      if (cohen_sutherland(seg, seg + 3, box)) f.lines.insert(f.lines.end(), seg, seg + 6);
    }
  }
}

}  // namespace easel
