// What the shaders share: colour packing, loading a triangle's vertex attributes,
// and perspective-correct interpolation of them.
#pragma once
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/simd.h"
#include "pipeline/frame.h"

namespace easel {
namespace raster {

// Float colour to RGBA8 (R in the low byte, alpha 255): round(c * 255), clamped.
// Written so that a NaN (a normal interpolated to zero length) gives 0, not garbage,
// and with selects, not branches: a channel's side of 0 and 1 changes from pixel to
// pixel, and a branch on it is mispredicted as often as not.
inline uint32_t to_byte(float c) {
  const float clamped = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
  return uint32_t(int32_t(clamped * 255.0f + 0.5f));  // the signed conversion is the cheaper
}
inline uint32_t pack_rgb(glm::vec3 c) {
  return 0xff000000u | to_byte(c.x) | (to_byte(c.y) << 8) | (to_byte(c.z) << 16);
}
// to_byte in four lanes: the same float operations, then the same truncation.
inline i4 to_byte(f4 c) {
  const f4 clamped = select_lanes(c > 0.0f, select_lanes(c < 1.0f, c, splat<f4>(1.0f)), f4{});
  return int_lanes(clamped * 255.0f + 0.5f);
}
// pack_rgb of one colour, its r g b in lanes 0 to 2: one conversion for the three
// channels, and the bytes gathered by narrowing (saturation changes none: each is
// 0 to 255 already).
inline uint32_t pack_rgb(f4 c) {
  const i4 b = to_byte(c);
#ifdef __wasm_simd128__
  const v128_t halves = wasm_u16x8_narrow_i32x4(v128_t(b), v128_t(b));
  return 0xff000000u | uint32_t(wasm_i32x4_extract_lane(wasm_u8x16_narrow_i16x8(halves, halves), 0));
#else
  return 0xff000000u | uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16;
#endif
}
// pack_rgb of four colours, one a lane.
inline i4 pack_rgb(const Vec3<f4>& c) {
  return (i4{} + int32_t(0xff000000u)) | to_byte(c.x) | (to_byte(c.y) << 8) | (to_byte(c.z) << 16);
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
  // weights() for four pixels, one a lane.
  Vec3<f4> weights(const Vec3<f4>& b) const {
    const Vec3<f4> q = {b.x * invW.x, b.y * invW.y, b.z * invW.z};
    return q * (splat<f4>(1.0f) / (q.x + q.y + q.z));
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
  // at() for four pixels, from their exact E1 and E2, two lanes at a time in double.
  f4 at4(i4 b1, i4 b2) const {
    const easel::d2 z = easel::d2{} + z0, s1 = easel::d2{} + d1, s2 = easel::d2{} + d2;
    return narrow(z + (widen_low(b1) * s1 + widen_low(b2) * s2), z + (widen_high(b1) * s1 + widen_high(b2) * s2));
  }
};

// Three vertices of one attribute, and the attribute at weights l.
struct Corner3 {
  glm::vec3 a[3];
  void load(const float* s, const uint32_t* v) { a[0] = load3(s, v[0]), a[1] = load3(s, v[1]), a[2] = load3(s, v[2]); }
  void fill(glm::vec3 c) { a[0] = a[1] = a[2] = c; }
  glm::vec3 at(glm::vec3 l) const { return l.x * a[0] + l.y * a[1] + l.z * a[2]; }
};

// Corner3 with each corner's x y z in lanes 0 to 2 of an f4: the same blend, each
// component's operations in the same order, three components at once.
inline f4 xyz_lanes(glm::vec3 v) { return f4{v.x, v.y, v.z, 0.0f}; }
struct CornerLanes {
  f4 a[3];
  void load(const float* s, const uint32_t* v) {
    for (int i = 0; i < 3; ++i) a[i] = xyz_lanes(load3(s, v[i]));
  }
  void fill(glm::vec3 c) { a[0] = a[1] = a[2] = xyz_lanes(c); }
  f4 at(glm::vec3 l) const { return splat<f4>(l.x) * a[0] + splat<f4>(l.y) * a[1] + splat<f4>(l.z) * a[2]; }
  // The attribute at four pixels' weights, a pixel a lane: component c of each.
  Vec3<f4> at(const Vec3<f4>& l) const {
    const auto component = [&](int c) { return l.x * a[0][c] + l.y * a[1][c] + l.z * a[2][c]; };
    return {component(0), component(1), component(2)};
  }
};

// glm::normalize on lanes 0 to 2: v * (1 / sqrt(dot(v, v))), the dot summed as glm
// sums it, (x + y) + z.
inline f4 normalize_xyz(f4 v) {
  const f4 sq = v * v;
  return v * splat<f4>(1.0f / std::sqrt((sq[0] + sq[1]) + sq[2]));
}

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
template <class Corners>
void load_normals(const Frame& f, const uint32_t* v, Corners& n) {
  if (f.normal.empty()) n.fill(face_normal(f, v));
  else n.load(f.normal.data(), v);
}

}  // namespace raster
}  // namespace easel
