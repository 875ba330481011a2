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
#include <cstring>
#include <type_traits>

#include <glm/gtc/type_ptr.hpp>

#include "core/simd.h"

#include "pipeline/inspect.h"
#include "pipeline/raster/raster.h"
#include "pipeline/runs.h"
#include "pipeline/stages.h"
#include "scene/scene.h"

namespace easel {

namespace {

enum Plane { kNear, kFar, kLeft, kRight, kBottom, kTop, kPlaneCount };

// Bits 0-5: outside a plane of the view volume. Bits 8-13: outside the same plane
// pushed out to the guard band (near and far are not pushed).
constexpr uint32_t kGuardShift = 8;

// A clip position (x y z w) of one vertex or four, in float or double.
template <class T>
struct Clip {
  T x, y, z, w;
};

// Signed distance of clip position c from plane p of the volume
// -g w <= x, y <= g w, -w <= z <= w: inside where it is >= 0.
template <class C, class T>
T distance(const C& c, int plane, T g) {
  switch (plane) {
    case kNear: return c.z + c.w;
    case kFar: return c.w - c.z;
    case kLeft: return c.x + g * c.w;
    case kRight: return g * c.w - c.x;
    case kBottom: return c.y + g * c.w;
    default: return g * c.w - c.y;
  }
}

template <class T>
auto outcode(const Clip<T>& c, float guard) {
  const T one = splat<T>(1), band = splat<T>(guard), zero = splat<T>(0);
  decltype(bit_where(c.x < c.x, 0)) code{};
  for (int p = 0; p < kPlaneCount; ++p) {
    code |= bit_where(distance(c, p, one) < zero, 1u << p);
    code |= bit_where(distance(c, p, p <= kFar ? one : band) < zero, 1u << (p + kGuardShift));
  }
  return code;
}

// The projection's entries, splatted across the lanes once before the vertex loop.
template <class T>
struct Projection {
  T m[4][4];
  explicit Projection(const glm::mat4& p) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = splat<T>(p[c][r]);
  }
  // P (x, y, z, 1) in glm's order of operations: (m0 x + m1 y) + (m2 z + m3).
  Clip<T> operator()(const Vec3<T>& p) const {
    const auto row = [&](int r) { return (m[0][r] * p.x + m[1][r] * p.y) + (m[2][r] * p.z + m[3][r]); };
    return {row(0), row(1), row(2), row(3)};
  }
};

// The divide and the viewport for clip position c of vertex v (w > 0); snapping
// rounds to the nearest 1/256 pixel, as GPUs do. In float for the vertices of the
// list: inside the guard band |x| < 2^14 pixels, so a float's 24-bit mantissa keeps
// about 1/1000 pixel before snapping. In double for the vertices clipping makes.
// A vertex with w <= 0 is never referenced by a drawn triangle (it is clipped
// away) and gets zeros.
//
// The streams are written through the pointers of a ScreenStreams: written through
// the frame, every store would make the compiler load the streams' addresses again.
struct ScreenStreams {
  int32_t* xy;
  float *z, *invW;
  float width, height;
  DepthMode depth;
  bool perspective;
  float reversedScale, reversedOffset;

  explicit ScreenStreams(Frame& f)
      : xy(f.screenXY.data()),
        z(f.screenZ.data()),
        invW(f.screenInvW.data()),
        width(float(f.target.width)),
        height(float(f.target.height)),
        depth(f.options->depth),
        perspective(f.options->camera.projection == easel::Projection::Perspective),
        reversedScale(f.reversedScale),
        reversedOffset(f.reversedOffset) {}

  // Window depth, from z/w mapped to [0, 1]; reversed under perspective from 1/w alone
  // (camera.cpp), which keeps the far depths' precision that z/w near 1 has lost.
  // Orthographic depth is linear in distance, with nothing crowding: reversed is 1 - it.
  template <class C, class T>
  T window_depth(const C& c, T iw) const {
    const T half = splat<T>(0.5);
    if (depth == DepthMode::Standard) return c.z * iw * half + half;
    if (perspective) return splat<T>(reversedScale) * iw - splat<T>(reversedOffset);
    return half - c.z * iw * half;
  }

  template <class C>
  void set(uint32_t v, const C& c) const {
    using T = decltype(c.w);
    const T zero = splat<T>(0), half = splat<T>(0.5);
    const auto front = c.w > zero;
    const T iw = splat<T>(1) / c.w;
    const T x = (c.x * iw * half + half) * splat<T>(width);
    const T y = (half - c.y * iw * half) * splat<T>(height);  // row 0 at the top
    const T depth = min_lanes(max_lanes(window_depth(c, iw), zero), splat<T>(1));
    // Held inside the int32 range before the conversion, which is undefined past it
    // in C++ (WebAssembly saturates). Only vertices in front and inside the guard
    // band (2^22 in 1/256 pixel) are drawn as they are; the rest, NaN at w = 0
    // included, may take any value here: they are clipped in double or not drawn.
    const T limit = splat<T>(0x1p30f);
    const auto snap = [&](T s) { return int_lanes(min_lanes(limit, max_lanes(-limit, nearest_lanes(s)))); };
    const auto sx = snap(x * splat<T>(kSubpixel)), sy = snap(y * splat<T>(kSubpixel));
    store(v, select_lanes(front, sx, decltype(sx){}), select_lanes(front, sy, decltype(sy){}),
          select_lanes(front, depth, zero), select_lanes(front, iw, zero));
  }

 private:
  template <class T>
  void store(uint32_t v, int32_t sx, int32_t sy, T depth, T iw) const {
    xy[2 * v] = sx;
    xy[2 * v + 1] = sy;
    z[v] = float(depth);
    invW[v] = float(iw);
  }
  void store(uint32_t v, i4 sx, i4 sy, f4 depth, f4 iw) const {
    const i4 pairs[2] = {__builtin_shufflevector(sx, sy, 0, 4, 1, 5), __builtin_shufflevector(sx, sy, 2, 6, 3, 7)};
    std::memcpy(xy + 2 * v, pairs, sizeof pairs);
    std::memcpy(z + v, &depth, sizeof depth);
    std::memcpy(invW + v, &iw, sizeof iw);
  }
};

inline void store_codes(uint16_t* codes, uint32_t v, uint32_t code) { codes[v] = uint16_t(code); }
inline void store_codes(uint16_t* codes, uint32_t v, i4 code) {
  for (int k = 0; k < 4; ++k) codes[v + k] = uint16_t(code[k]);
}

// Projects the list's vertices, four at a time and in runs on the frame's threads
// (runs.h), sizes the screen streams to them
// and fills them, with each vertex's outcode for the triangles that share it;
// clipping appends.
void list_to_screen(Frame& f, float guard) {
  const uint32_t V = f.vertexCount();
  f.screenXY.resize(2 * size_t(V));
  f.screenZ.resize(V);
  f.screenInvW.resize(V);
  f.outcodes.resize(V);
  const ScreenStreams screen(f);
  const Projection<f4> four(f.projMatrix);
  const Projection<float> one(f.projMatrix);
  const float* position = f.position.data();
  uint16_t* codes = f.outcodes.data();
  for_vertices_in_runs(f, 0, V, [=](auto lanes, uint32_t v) {
    using T = decltype(lanes);
    Clip<T> c;
    if constexpr (std::is_same_v<T, f4>) c = four(load3<T>(position, v));
    else c = one(load3<T>(position, v));
    store_codes(codes, v, outcode(c, guard));
    screen.set(v, c);
  });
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
  const uint32_t v = f.vertexCount() - 1;
  f.screenXY.resize(2 * size_t(v) + 2);
  f.screenZ.resize(v + 1);
  f.screenInvW.resize(v + 1);
  ScreenStreams(f).set(v, c);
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
//
// `made` is null but when the pixel inspector runs the stage (inspect.h): then each
// new vertex is noted there with its two corners, its plane and its t.
Corner crossing(Frame& f, const Corner& in, const Corner& out, int p, double g, ClipRecord* made) {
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
  const uint32_t v = make_vertex(f, in.v, out.v, t, c);
  if (made) made->vertices.push_back({v, in.v, out.v, made->triangle, uint32_t(p), t});
  return {v, c};
}

constexpr int kMaxPolygon = 3 + kPlaneCount;  // each plane adds at most one vertex

// Sutherland-Hodgman: clips the polygon to each plane in `planes`; returns its size.
int clip_polygon(Frame& f, Corner* poly, int n, uint32_t planes, double guard, ClipRecord* made) {
  Corner out[kMaxPolygon];
  for (int p = 0; p < kPlaneCount && n > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    const double g = p <= kFar ? 1.0 : guard;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Corner &a = poly[i], &b = poly[(i + 1) % n];
      const bool aIn = distance(a.c, p, g) >= 0, bIn = distance(b.c, p, g) >= 0;
      if (aIn) out[m++] = a;
      if (aIn != bIn) out[m++] = aIn ? crossing(f, a, b, p, g, made) : crossing(f, b, a, p, g, made);
    }
    std::copy(out, out + m, poly);
    n = m;
  }
  return n;
}

// The draw list, written through pointers kept here: a vector's push_back would
// load and store its end for every number. Sized for one triangle per visible
// triangle; a fan that clipping makes beyond that grows it.
class DrawList {
 public:
  explicit DrawList(Frame& f) : f_(f) { fit(uint32_t(f.visible.size())); }
  ~DrawList() { fit(n_); }

  void emit(uint32_t a, uint32_t b, uint32_t c, uint32_t id) {
    if (n_ == room_) fit(2 * room_ + 16);
    tris_[3 * n_] = a;
    tris_[3 * n_ + 1] = b;
    tris_[3 * n_ + 2] = c;
    ids_[n_++] = id;
  }

 private:
  void fit(uint32_t n) {
    f_.drawTris.resize(3 * size_t(n));
    f_.drawIds.resize(n);
    tris_ = f_.drawTris.data();
    ids_ = f_.drawIds.data();
    room_ = n;
  }

  Frame& f_;
  uint32_t *tris_ = nullptr, *ids_ = nullptr;
  uint32_t n_ = 0, room_ = 0;
};

// Most triangles are emitted as they are. The few with a vertex outside the guard
// band (or the near or far plane) are clipped in double, from clip positions worked
// out again from the view positions: such a vertex may lie 10^7 pixels off screen,
// where the float product already rounds to a pixel or more, and an edge through it
// would come on screen moved by as much.
void clip_triangles(Frame& f, const glm::dmat4& proj, float guard, ClipRecord* made) {
  const uint32_t* idx = f.list->indices.data();
  const uint16_t* code = f.outcodes.data();
  DrawList draw(f);
  for (uint32_t t : f.visible) {
    const uint32_t v[3] = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
    const uint32_t c0 = code[v[0]], c1 = code[v[1]], c2 = code[v[2]];
    if (c0 & c1 & c2 & 0x3f) continue;  // wholly outside one plane of the view volume
    const uint32_t crossing = ((c0 | c1 | c2) >> kGuardShift) & 0x3f;
    if (!crossing) {
      draw.emit(v[0], v[1], v[2], t);
      continue;
    }
    Corner poly[kMaxPolygon];  // f.position grows as clipping makes vertices: read it afresh
    for (int i = 0; i < 3; ++i) poly[i] = {v[i], proj * glm::dvec4(glm::make_vec3(&f.position[3 * v[i]]), 1.0)};
    if (made) made->triangle = t;
    const int n = clip_polygon(f, poly, 3, crossing, guard, made);
    for (int i = 1; i + 1 < n; ++i) draw.emit(poly[0].v, poly[i].v, poly[i + 1].v, t);  // a fan
  }
}

void project_and_clip(Frame& f, ClipRecord* made) {
  const float W = float(f.target.width), H = float(f.target.height);
  // The guard band as a multiple of w: screen x stays within W/2 + guard * W/2.
  const float guard = float(kGuardBandPixels) / std::max(W, H);
  list_to_screen(f, guard);
  clip_triangles(f, glm::dmat4(f.projMatrix), guard, made);
  f.trianglesDrawn = uint32_t(f.drawIds.size());
}

}  // namespace

void stage_screen(Frame& f) { project_and_clip(f, nullptr); }

void stage_screen_recording(Frame& f, ClipRecord& made) {
  made.vertices.clear();
  project_and_clip(f, &made);
}

}  // namespace easel
