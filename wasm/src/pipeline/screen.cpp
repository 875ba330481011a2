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

#include "pipeline/raster/raster.h"
#include "pipeline/stages.h"
#include "scene/scene.h"

namespace easel {

namespace {

enum Plane { kNear, kFar, kLeft, kRight, kBottom, kTop, kPlaneCount };

// Bits 0-5: outside a plane of the view volume. Bits 8-13: outside the same plane
// pushed out to the guard band (near and far are not pushed).
constexpr uint32_t kGuardShift = 8;

float distance(const float* c, int plane, float g) {
  switch (plane) {
    case kNear: return c[2] + c[3];
    case kFar: return c[3] - c[2];
    case kLeft: return c[0] + g * c[3];
    case kRight: return g * c[3] - c[0];
    case kBottom: return c[1] + g * c[3];
    default: return g * c[3] - c[1];
  }
}

uint32_t outcode(const float* c, float guard) {
  uint32_t code = 0;
  for (int p = 0; p < kPlaneCount; ++p) {
    if (distance(c, p, 1.0f) < 0) code |= 1u << p;
    if (distance(c, p, p <= kFar ? 1.0f : guard) < 0) code |= 1u << (p + kGuardShift);
  }
  return code;
}

void append_lerp(Stream<float>& s, int width, uint32_t a, uint32_t b, float t) {
  if (s.empty()) return;
  for (int k = 0; k < width; ++k) s.push_back(s[width * a + k] + t * (s[width * b + k] - s[width * a + k]));
}

// A new vertex on edge a-b at parameter t, in every stream the frame carries.
// push_back keeps the streams' capacity from frame to frame.
uint32_t make_vertex(Frame& f, uint32_t a, uint32_t b, float t) {
  append_lerp(f.clip, 4, a, b, t);
  append_lerp(f.position, 3, a, b, t);
  append_lerp(f.normal, 3, a, b, t);
  append_lerp(f.color, 3, a, b, t);
  append_lerp(f.uv, 2, a, b, t);
  append_lerp(f.tangent, 3, a, b, t);
  return f.vertexCount() - 1;
}

// The new vertex where edge a-b crosses plane p, put exactly on the plane: the
// blend leaves it a rounding error to either side, which would put its depth a
// hair outside 0..1 (near and far) or its x, y outside the guard band.
uint32_t vertex_on_plane(Frame& f, uint32_t a, uint32_t b, float t, int p, float g) {
  uint32_t v = make_vertex(f, a, b, t);
  float* c = &f.clip[4 * v];
  switch (p) {
    case kNear: c[2] = -c[3]; break;
    case kFar: c[2] = c[3]; break;
    case kLeft: c[0] = -g * c[3]; break;
    case kRight: c[0] = g * c[3]; break;
    case kBottom: c[1] = -g * c[3]; break;
    default: c[1] = g * c[3]; break;
  }
  return v;
}

constexpr int kMaxPolygon = 3 + kPlaneCount;  // each plane adds at most one vertex

// Sutherland-Hodgman: clips the polygon to each plane in `planes`; returns its size.
int clip_polygon(Frame& f, uint32_t* poly, int n, uint32_t planes, float guard) {
  uint32_t out[kMaxPolygon];
  for (int p = 0; p < kPlaneCount && n > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    const float g = p <= kFar ? 1.0f : guard;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      uint32_t a = poly[i], b = poly[(i + 1) % n];
      float da = distance(&f.clip[4 * a], p, g), db = distance(&f.clip[4 * b], p, g);
      if (da >= 0) out[m++] = a;
      if ((da >= 0) != (db >= 0)) out[m++] = vertex_on_plane(f, a, b, da / (da - db), p, g);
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

void clip_triangles(Frame& f, float guard) {
  const uint32_t* idx = f.list->indices.data();
  f.drawTris.clear();
  f.drawIds.clear();
  for (uint32_t t : f.visible) {
    uint32_t poly[kMaxPolygon] = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
    uint32_t c0 = outcode(&f.clip[4 * poly[0]], guard), c1 = outcode(&f.clip[4 * poly[1]], guard),
             c2 = outcode(&f.clip[4 * poly[2]], guard);
    if (c0 & c1 & c2 & 0x3f) continue;  // wholly outside one plane of the view volume
    uint32_t crossing = ((c0 | c1 | c2) >> kGuardShift) & 0x3f;
    if (!crossing) {
      emit(f, poly[0], poly[1], poly[2], t);
      continue;
    }
    int n = clip_polygon(f, poly, 3, crossing, guard);
    for (int i = 1; i + 1 < n; ++i) emit(f, poly[0], poly[i], poly[i + 1], t);  // a fan
  }
}

// The divide and the viewport, in float: inside the guard band |x| < 2^14 pixels,
// so a float's 24-bit mantissa keeps better than 1/1000 pixel before snapping.
// Snapping rounds to the nearest 1/256 pixel, as GPUs do.
void to_screen(Frame& f) {
  const uint32_t N = f.vertexCount();
  const float W = float(f.target.width), H = float(f.target.height);
  f.screenXY.resize(2 * size_t(N));
  f.screenZ.resize(N);
  f.screenInvW.resize(N);
  for (uint32_t v = 0; v < N; ++v) {
    const float* c = &f.clip[4 * v];
    if (!(c[3] > 0)) {  // never referenced by a drawn triangle: clipped away
      f.screenXY[2 * v] = f.screenXY[2 * v + 1] = 0;
      f.screenZ[v] = f.screenInvW[v] = 0;
      continue;
    }
    const float iw = 1.0f / c[3];
    const float x = (c[0] * iw * 0.5f + 0.5f) * W;
    const float y = (0.5f - c[1] * iw * 0.5f) * H;  // row 0 at the top
    f.screenXY[2 * v] = int32_t(std::lrint(x * kSubpixel));
    f.screenXY[2 * v + 1] = int32_t(std::lrint(y * kSubpixel));
    f.screenZ[v] = glm::clamp(c[2] * iw * 0.5f + 0.5f, 0.0f, 1.0f);
    f.screenInvW[v] = iw;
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
  // The guard band as a multiple of w: screen x stays within W/2 + guard * W/2.
  const float guard = float(kGuardBandPixels) / std::max(W, H);
  clip_triangles(f, guard);
  to_screen(f);
  f.trianglesDrawn = uint32_t(f.drawIds.size());
}

}  // namespace easel
