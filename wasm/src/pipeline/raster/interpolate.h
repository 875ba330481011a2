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
