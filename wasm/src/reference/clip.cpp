// The reference renderer's screen stage: clipping in homogeneous space, the
// divide, the viewport and snapping, in double.
//
// Near must be clipped to (a vertex at or behind the eye has w <= 0 and cannot be
// divided) and far bounds the depth. The sides are left to the rasterizer's
// bounding box, whose 128-bit edge functions take any snapped vertex exactly
// (coverage.h), out to a band 2^40 pixels (1.1e12) around the screen: no vertex
// inside it is ever moved, so a triangle reaching 10^7 pixels off screen is drawn
// exactly as snapped. Only a vertex beyond the band, where 1/256 pixel is no
// longer a number a double holds, is clipped away at the band; the vertex made
// there is blended from the one inside, so it lies within ~2^40 * 2^-52 = 2e-4
// pixel of the true edge.
#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/geometry.h"

namespace easel {
namespace reference {

namespace {

constexpr double kSubpixel = 256;                // vertices snap to 1/256 pixel
constexpr double kBandPixels = 1099511627776.0;  // 2^40: snapped coordinates stay below 2^49

enum Plane { kNear, kFar, kLeft, kRight, kBottom, kTop, kPlanes };

// Signed distance to plane p of the volume -g w <= x, y <= g w, -w <= z <= w.
double distance(const glm::dvec4& c, int p, double g) {
  switch (p) {
    case kNear: return c.z + c.w;
    case kFar: return c.w - c.z;
    case kLeft: return c.x + g * c.w;
    case kRight: return g * c.w - c.x;
    case kBottom: return c.y + g * c.w;
    default: return g * c.w - c.y;
  }
}

// Outside bits, one per plane, for the volume with sides at g.
uint32_t outcode(const glm::dvec4& c, double g) {
  uint32_t code = 0;
  for (int p = 0; p < kPlanes; ++p) code |= uint32_t(distance(c, p, g) < 0) << p;
  return code;
}

// The vertex at t along a -> b: every attribute by the same linear blend as the
// clip position, which is what makes clipping in clip space correct.
Vertex lerp(const Vertex& a, const Vertex& b, double t) {
  Vertex v;
  v.clip = glm::mix(a.clip, b.clip, t);
  v.pos = glm::mix(a.pos, b.pos, t);
  v.nrm = glm::mix(a.nrm, b.nrm, t);
  v.tan = glm::mix(a.tan, b.tan, t);
  v.col = glm::mix(a.col, b.col, t);
  v.uv = glm::mix(a.uv, b.uv, t);
  return v;
}

// Where edge in -> out crosses plane p, put exactly on it. Blending from the inside
// vertex keeps the error to the size of what is inside, however far `out` lies; and
// both triangles sharing the edge make the very same vertex, bit for bit.
uint32_t crossing(Frame& f, uint32_t in, uint32_t out, int p, double g) {
  const double di = distance(f.vertices[in].clip, p, g), dout = distance(f.vertices[out].clip, p, g);
  Vertex v = lerp(f.vertices[in], f.vertices[out], di / (di - dout));
  glm::dvec4& c = v.clip;
  switch (p) {
    case kNear: c.z = -c.w; break;
    case kFar: c.z = c.w; break;
    case kLeft: c.x = -g * c.w; break;
    case kRight: c.x = g * c.w; break;
    case kBottom: c.y = -g * c.w; break;
    default: c.y = g * c.w; break;
  }
  f.vertices.push_back(v);
  return uint32_t(f.vertices.size() - 1);
}

constexpr int kMaxPolygon = 3 + kPlanes;  // each plane adds at most one vertex

// Sutherland-Hodgman against the planes in `planes`; returns the polygon's size.
int clip_polygon(Frame& f, uint32_t* poly, int n, uint32_t planes, double band) {
  for (int p = 0; p < kPlanes && n > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    const double g = p <= kFar ? 1.0 : band;
    uint32_t out[kMaxPolygon];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const uint32_t a = poly[i], b = poly[(i + 1) % n];
      const bool aIn = distance(f.vertices[a].clip, p, g) >= 0, bIn = distance(f.vertices[b].clip, p, g) >= 0;
      if (aIn) out[m++] = a;
      if (aIn != bIn) out[m++] = aIn ? crossing(f, a, b, p, g) : crossing(f, b, a, p, g);
    }
    std::copy(out, out + m, poly);
    n = m;
  }
  return n;
}

// To nearest, ties to even: the rounding of the screen stage's lrint.
int64_t snap(double pixels) { return int64_t(std::nearbyint(pixels * kSubpixel)); }

// The divide and the viewport: row 0 at the top, window depth in [0, 1].
void to_screen(Vertex& v, int W, int H) {
  const double iw = 1.0 / v.clip.w;
  v.x = snap((v.clip.x * iw * 0.5 + 0.5) * W);
  v.y = snap((0.5 - v.clip.y * iw * 0.5) * H);
  v.z = glm::clamp(v.clip.z * iw * 0.5 + 0.5, 0.0, 1.0);
  v.invW = iw;
}

}  // namespace

void clip_and_project(Frame& f) {
  f.drawTris.clear();
  f.drawIds.clear();
  // The band as a multiple of w: screen x stays within W/2 + band * W/2.
  const double band = kBandPixels / std::max(f.width, f.height);
  for (uint32_t t : f.visible) {
    uint32_t poly[kMaxPolygon] = {f.indices[3 * t], f.indices[3 * t + 1], f.indices[3 * t + 2]};
    const glm::dvec4 &a = f.vertices[poly[0]].clip, &b = f.vertices[poly[1]].clip, &c = f.vertices[poly[2]].clip;
    if (outcode(a, 1) & outcode(b, 1) & outcode(c, 1)) continue;  // wholly outside one plane of the view
    const uint32_t planes = outcode(a, band) | outcode(b, band) | outcode(c, band);
    const int n = planes ? clip_polygon(f, poly, 3, planes, band) : 3;
    for (int i = 1; i + 1 < n; ++i) {  // a fan, in the pipeline's order
      f.drawTris.insert(f.drawTris.end(), {poly[0], poly[i], poly[i + 1]});
      f.drawIds.push_back(t);
    }
  }
  // Only drawn vertices are divided: after clipping to near they all have w > 0.
  std::vector<uint8_t> done(f.vertices.size(), 0);
  for (uint32_t v : f.drawTris)
    if (!done[v]) to_screen(f.vertices[v], f.width, f.height), done[v] = 1;
}

}  // namespace reference
}  // namespace easel
