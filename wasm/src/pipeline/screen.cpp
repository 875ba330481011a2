// The screen stage (A5, A9): projection to clip space, clipping, the perspective
// divide, the viewport, and snapping to 1/256 pixel.
//
// Clipping happens in homogeneous clip space (-w <= x, y, z <= w), before the
// divide, where it is linear: a vertex made on a clip edge takes its attributes
// by the same linear blend as its position. Triangles are clipped against the
// near and far planes (a vertex at or behind the eye has w <= 0 and must never be
// divided) and against a guard band far outside the viewport, which bounds the
// screen coordinates so that the raster stage's fixed-point edge functions cannot
// overflow. Inside the guard band the raster stage's bounding box does the rest.
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "pipeline/raster/raster.h"
#include "pipeline/stages.h"
#include "scene/scene.h"

namespace easel {

namespace {

enum Plane { kNear, kFar, kLeft, kRight, kBottom, kTop, kPlaneCount };

// Bits 0-5: outside a plane of the view volume. Bits 8-13: outside the same plane
// pushed out to the guard band (near and far are not pushed).
constexpr uint32_t kGuardShift = 8;

// Signed distance of clip position c from plane p of the volume
// -g w <= x, y <= g w, -w <= z <= w: inside where it is >= 0.
template <class T>
T distance(const glm::vec<4, T>& c, int plane, T g) {
  switch (plane) {
    case kNear: return c.z + c.w;
    case kFar: return c.w - c.z;
    case kLeft: return c.x + g * c.w;
    case kRight: return g * c.w - c.x;
    case kBottom: return c.y + g * c.w;
    default: return g * c.w - c.y;
  }
}

glm::vec4 clip_of(const Frame& f, uint32_t v) { return glm::make_vec4(&f.clip[4 * v]); }

uint32_t outcode(const glm::vec4& c, float guard) {
  uint32_t code = 0;
  for (int p = 0; p < kPlaneCount; ++p) {
    if (distance(c, p, 1.0f) < 0) code |= 1u << p;
    if (distance(c, p, p <= kFar ? 1.0f : guard) < 0) code |= 1u << (p + kGuardShift);
  }
  return code;
}

// The divide and the viewport for clip position c of vertex v (w > 0); snapping
// rounds to the nearest 1/256 pixel, as GPUs do. In float for the vertices of the
// list: inside the guard band |x| < 2^14 pixels, so a float's 24-bit mantissa keeps
// about 1/1000 pixel before snapping. In double for the vertices clipping makes.
template <class T>
void to_screen(Frame& f, uint32_t v, const glm::vec<4, T>& c) {
  const T iw = T(1) / c.w;
  const T x = (c.x * iw * T(0.5) + T(0.5)) * T(f.target.width);
  const T y = (T(0.5) - c.y * iw * T(0.5)) * T(f.target.height);  // row 0 at the top
  f.screenXY[2 * v] = int32_t(std::lrint(x * kSubpixel));
  f.screenXY[2 * v + 1] = int32_t(std::lrint(y * kSubpixel));
  f.screenZ[v] = float(glm::clamp(c.z * iw * T(0.5) + T(0.5), T(0), T(1)));
  f.screenInvW[v] = float(iw);
}

// Sizes the screen streams to the list's vertices and fills them; clipping appends.
void list_to_screen(Frame& f) {
  const uint32_t V = f.vertexCount();
  f.screenXY.resize(2 * size_t(V));
  f.screenZ.resize(V);
  f.screenInvW.resize(V);
  for (uint32_t v = 0; v < V; ++v) {
    const glm::vec4 c = clip_of(f, v);
    if (c.w > 0) {
      to_screen(f, v, c);
    } else {  // never referenced by a drawn triangle: clipped away
      f.screenXY[2 * v] = f.screenXY[2 * v + 1] = 0;
      f.screenZ[v] = f.screenInvW[v] = 0;
    }
  }
}

// A corner of a polygon being clipped: its vertex, and its clip position in double.
struct Corner {
  uint32_t v;
  glm::dvec4 c;
};

// Stream s (width floats a vertex) gains in + t (out - in), blended in double.
void append_lerp(Stream<float>& s, int width, uint32_t in, uint32_t out, double t) {
  if (s.empty()) return;
  for (int k = 0; k < width; ++k) {
    const double a = s[width * in + k], b = s[width * out + k];
    s.push_back(float(a + t * (b - a)));
  }
}

// A new vertex at clip position c, t along edge in -> out, in every stream the frame
// carries, and on screen. push_back keeps the streams' capacity from frame to frame.
uint32_t make_vertex(Frame& f, uint32_t in, uint32_t out, double t, const glm::dvec4& c) {
  append_lerp(f.position, 3, in, out, t);
  append_lerp(f.normal, 3, in, out, t);
  append_lerp(f.color, 3, in, out, t);
  append_lerp(f.uv, 2, in, out, t);
  append_lerp(f.tangent, 3, in, out, t);
  for (int k = 0; k < 4; ++k) f.clip.push_back(float(c[k]));
  const uint32_t v = f.vertexCount() - 1;
  f.screenXY.resize(2 * size_t(v) + 2);
  f.screenZ.resize(v + 1);
  f.screenInvW.resize(v + 1);
  to_screen(f, v, c);
  return v;
}

// Where edge in -> out crosses plane p (in inside, out not), in double and blended
// from the inside corner: t = d_in / (d_in - d_out) is the share of the edge that
// lies inside, and in + t (out - in) is then exact to ~2^-53 of what lies inside the
// band, however far `out` lies (10^7 pixels off screen, or behind the eye). The
// triangles that share the edge blend the same numbers the same way round, so they
// make the very same vertex. It is put exactly on the plane: the blend leaves it a
// rounding error to either side, which would put its depth a hair outside 0..1
// (near and far) or its x, y outside the guard band.
Corner crossing(Frame& f, const Corner& in, const Corner& out, int p, double g) {
  const double din = distance(in.c, p, g), dout = distance(out.c, p, g);
  const double t = din / (din - dout);
  glm::dvec4 c = in.c + t * (out.c - in.c);
  switch (p) {
    case kNear: c.z = -c.w; break;
    case kFar: c.z = c.w; break;
    case kLeft: c.x = -g * c.w; break;
    case kRight: c.x = g * c.w; break;
    case kBottom: c.y = -g * c.w; break;
    default: c.y = g * c.w; break;
  }
  return {make_vertex(f, in.v, out.v, t, c), c};
}

constexpr int kMaxPolygon = 3 + kPlaneCount;  // each plane adds at most one vertex

// Sutherland-Hodgman: clips the polygon to each plane in `planes`; returns its size.
int clip_polygon(Frame& f, Corner* poly, int n, uint32_t planes, double guard) {
  Corner out[kMaxPolygon];
  for (int p = 0; p < kPlaneCount && n > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    const double g = p <= kFar ? 1.0 : guard;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Corner &a = poly[i], &b = poly[(i + 1) % n];
      const bool aIn = distance(a.c, p, g) >= 0, bIn = distance(b.c, p, g) >= 0;
      if (aIn) out[m++] = a;
      if (aIn != bIn) out[m++] = aIn ? crossing(f, a, b, p, g) : crossing(f, b, a, p, g);
    }
    std::copy(out, out + m, poly);
    n = m;
  }
  return n;
}

void emit(Frame& f, uint32_t a, uint32_t b, uint32_t c, uint32_t id) {
  f.drawTris.push_back(a);
  f.drawTris.push_back(b);
  f.drawTris.push_back(c);
  f.drawIds.push_back(id);
}

// Most triangles are emitted as they are. The few with a vertex outside the guard
// band (or the near or far plane) are clipped in double, from clip positions worked
// out again from the view positions: such a vertex may lie 10^7 pixels off screen,
// where the float product already rounds to a pixel or more, and an edge through it
// would come on screen moved by as much.
void clip_triangles(Frame& f, const glm::dmat4& proj, float guard) {
  const uint32_t* idx = f.list->indices.data();
  f.drawTris.clear();
  f.drawIds.clear();
  for (uint32_t t : f.visible) {
    const uint32_t v[3] = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
    const uint32_t c0 = outcode(clip_of(f, v[0]), guard), c1 = outcode(clip_of(f, v[1]), guard),
                   c2 = outcode(clip_of(f, v[2]), guard);
    if (c0 & c1 & c2 & 0x3f) continue;  // wholly outside one plane of the view volume
    const uint32_t crossing = ((c0 | c1 | c2) >> kGuardShift) & 0x3f;
    if (!crossing) {
      emit(f, v[0], v[1], v[2], t);
      continue;
    }
    Corner poly[kMaxPolygon];  // f.position grows as clipping makes vertices: read it afresh
    for (int i = 0; i < 3; ++i) poly[i] = {v[i], proj * glm::dvec4(glm::make_vec3(&f.position[3 * v[i]]), 1.0)};
    const int n = clip_polygon(f, poly, 3, crossing, guard);
    for (int i = 1; i + 1 < n; ++i) emit(f, poly[0].v, poly[i].v, poly[i + 1].v, t);  // a fan
  }
}

}  // namespace

void stage_screen(Frame& f) {
  const float W = float(f.target.width), H = float(f.target.height);
  const uint32_t V = f.vertexCount();
  f.clip.resize(4 * size_t(V));
  for (uint32_t v = 0; v < V; ++v) {
    glm::vec4 c = f.projMatrix * glm::vec4(f.position[3 * v], f.position[3 * v + 1], f.position[3 * v + 2], 1.0f);
    f.clip[4 * v] = c.x;
    f.clip[4 * v + 1] = c.y;
    f.clip[4 * v + 2] = c.z;
    f.clip[4 * v + 3] = c.w;
  }
  list_to_screen(f);
  // The guard band as a multiple of w: screen x stays within W/2 + guard * W/2.
  const float guard = float(kGuardBandPixels) / std::max(W, H);
  clip_triangles(f, glm::dmat4(f.projMatrix), guard);
  f.trianglesDrawn = uint32_t(f.drawIds.size());
}

}  // namespace easel
