// What the shaders share: colour packing, loading a triangle's vertex attributes,
// and perspective-correct interpolation of them.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "pipeline/frame.h"

namespace easel {
namespace raster {

// Float colour to RGBA8 (R in the low byte, alpha 255): round(c * 255), clamped.
// Written so that a NaN (a normal interpolated to zero length) gives 0, not garbage.
inline uint32_t to_byte(float c) { return c > 0.0f ? (c < 1.0f ? uint32_t(c * 255.0f + 0.5f) : 255u) : 0u; }
inline uint32_t pack_rgb(glm::vec3 c) {
  return 0xff000000u | to_byte(c.x) | (to_byte(c.y) << 8) | (to_byte(c.z) << 16);
}

inline glm::vec3 load3(const float* s, uint32_t i) { return glm::vec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]); }
inline glm::vec2 load2(const float* s, uint32_t i) { return glm::vec2(s[2 * i], s[2 * i + 1]); }

// Perspective-correct weights. Screen-space barycentrics b are affine in pixel x
// and y, but a view-space attribute a is not: a/w is (w = the clip-space w, the
// view-space depth). So interpolate a/w and 1/w affinely and divide:
//   l_i = (b_i / w_i) / sum_j (b_j / w_j),   a = sum_i l_i a_i.
struct Perspective {
  glm::vec3 invW{1.0f};
  void load(const Frame& f, const uint32_t* v) {
    invW = glm::vec3(f.screenInvW[v[0]], f.screenInvW[v[1]], f.screenInvW[v[2]]);
  }
  glm::vec3 weights(glm::vec3 b) const {
    glm::vec3 q = b * invW;
    return q * (1.0f / (q.x + q.y + q.z));
  }
};

// Window depth across a triangle, affine in screen space:
//   z = z0 + (b1 (z1 - z0) + b2 (z2 - z0)) / area
// with b1, b2 the weights of vertices 1 and 2 in units of 1 / area: the edge
// functions E1, E2 and twice the area for the half-space rasterizer, barycentrics
// and 1 for the DDA.
//
// Two triangles on one plane must give a shared pixel the very same depth, or the
// strict depth test lets the second win wherever its rounding comes out lower (they
// z-fight). The textbook b0 z0 + b1 z1 + b2 z2 fails even a constant depth: float
// barycentrics sum to 1 only within an ulp. From z0, a constant depth is exactly z0
// from any triangle, in float or in double. A tilted plane needs more, since the
// roundings of b and of each product depend on the triangle. In double, from exact
// integer E, the sum is within a few 2^-53 of the plane's value at the pixel centre,
// (E0 z0 + E1 z1 + E2 z2) / area, which is the same whichever triangle of the plane
// it is and whichever vertex is z0. That is 2^27 times finer than a float step of
// depth, so every triangle rounds it to the same float unless it falls that close to
// a midpoint between two floats (odds ~1e-8 a pixel). The brackets keep the sum the
// same when vertices 1 and 2 trade places.
// "One plane": the vertices' float depths coplanar over their snapped x, y. Always so
// for a constant depth, and under an orthographic camera whose depth mapping is exact
// in float; under perspective, snapping moves each vertex off the plane by up to 1/512
// pixel, and the nearer of the two planes then wins, as it should.
template <class T>
struct PlaneDepth {
  T z0, d1, d2;
  PlaneDepth(glm::vec3 z, T area) : z0(z.x), d1((T(z.y) - z0) / area), d2((T(z.z) - z0) / area) {}
  float at(T b1, T b2) const { return float(z0 + (b1 * d1 + b2 * d2)); }
};

// Three vertices of one attribute, and the attribute at weights l.
struct Corner3 {
  glm::vec3 a[3];
  void load(const float* s, const uint32_t* v) { a[0] = load3(s, v[0]), a[1] = load3(s, v[1]), a[2] = load3(s, v[2]); }
  void fill(glm::vec3 c) { a[0] = a[1] = a[2] = c; }
  glm::vec3 at(glm::vec3 l) const { return l.x * a[0] + l.y * a[1] + l.z * a[2]; }
};

struct Corner2 {
  glm::vec2 a[3];
  // Repeat wrapping is periodic, so whole turns of the texture can be taken off
  // before interpolating: with u near 10^4 the sum l0*u0 + l1*u1 + l2*u2 would keep
  // only ~10 fractional bits; shifted near 0 it keeps ~23. (Clamp is not periodic.)
  void load(const float* s, const uint32_t* v, bool periodic) {
    a[0] = load2(s, v[0]), a[1] = load2(s, v[1]), a[2] = load2(s, v[2]);
    glm::vec2 turns = periodic ? glm::floor(a[0]) : glm::vec2(0.0f);
    for (glm::vec2& x : a) x -= turns;
  }
  glm::vec2 at(glm::vec3 l) const { return l.x * a[0] + l.y * a[1] + l.z * a[2]; }
};

// The plane's normal from the view-space corners, counter-clockwise as given.
inline glm::vec3 face_normal(const Frame& f, const uint32_t* v) {
  const float* p = f.position.data();
  glm::vec3 n = glm::cross(load3(p, v[1]) - load3(p, v[0]), load3(p, v[2]) - load3(p, v[0]));
  float len2 = glm::dot(n, n);
  return len2 > 0 ? n / glm::sqrt(len2) : glm::vec3(0, 0, 1);
}

// Vertex normals, or the face normal at all three corners when there are none.
inline void load_normals(const Frame& f, const uint32_t* v, Corner3& n) {
  if (f.normal.empty()) n.fill(face_normal(f, v));
  else n.load(f.normal.data(), v);
}

}  // namespace raster
}  // namespace easel
