// The Phong lighting model shared by the view stage (flat, Gouraud: per face or
// vertex) and the raster stage (Phong, bump: per pixel). Everything in view space.
#pragma once
#include <cmath>

#include <glm/glm.hpp>

#include "core/simd.h"

namespace easel {

enum class LightKind : int { Directional = 0, Point = 1 };

struct Light {
  LightKind kind = LightKind::Directional;
  glm::vec3 vector{0, 0, 1};  // directional: direction towards the light; point: position
  glm::vec3 color{1, 1, 1};
};

struct Material {
  glm::vec3 albedo{0.8f, 0.8f, 0.8f};
  float ambient = 0.12f, diffuse = 0.85f, specular = 0.35f, shininess = 32;
};

constexpr int kMaxLights = 4;

struct Lights {
  Light light[kMaxLights];
  int count = 0;
};

// A unit vector along d, or `otherwise` when d has no direction (zero length).
template <class T>
Vec3<T> direction_or(const Vec3<T>& d, const Vec3<T>& otherwise) {
  const T len2 = dot(d, d);
  return select3((len2 > 0) & (len2 < splat<T>(INFINITY)), d / sqrt_lanes(len2), otherwise);
}

// x^n for the specular term, x in [0, 1]. A whole exponent up to 1024 (every
// material here) is a chain of squarings in double: for n = 32 five of them, each
// adding half a double ulp, so the float it rounds to is the correctly rounded
// power, closer than powf (up to 0.82 float ulp off), at a fraction of its cost.
inline bool whole_exponent(float n) { return n >= 0 && n <= 1024 && n == float(int(n)); }

template <class Wide>
Wide power_by_squaring(Wide x, int n) {
  Wide result = Wide{} + 1;
  for (; n; n >>= 1, x *= x)
    if (n & 1) result *= x;
  return result;
}

inline float specular_power(float x, float n) {
  return whole_exponent(n) ? float(power_by_squaring(double(x), int(n))) : std::pow(x, n);
}

inline f4 specular_power(f4 x, float n) {
  if (!whole_exponent(n)) return pow_lanes(x, n);
  return narrow(power_by_squaring(widen_low(x), int(n)), power_by_squaring(widen_high(x), int(n)));
}

// I = ka*albedo + sum over lights of (kd*max(N.L,0)*albedo + ks*max(R.V,0)^n) * light colour,
// for one point or four. p is the view-space point (the eye is at the origin), n a
// unit normal. A light that lights none of the points is skipped.
template <class T>
Vec3<T> phong(const Vec3<T>& p, const Vec3<T>& n, const Vec3<T>& albedo, const Material& m, const Lights& lights) {
  const Vec3<T> v = direction_or(-p, splat3<T>(0, 0, 1));  // towards the eye
  Vec3<T> c = splat<T>(m.ambient) * albedo;
  for (int i = 0; i < lights.count; ++i) {
    const Light& l = lights.light[i];
    const Vec3<T> at = splat3<T>(l.vector.x, l.vector.y, l.vector.z);
    // A point light at the surface point itself lights it head on.
    const Vec3<T> L = l.kind == LightKind::Directional ? at : direction_or(at - p, n);
    const T nl = dot(n, L);
    const auto lit = (nl > 0) | (nl != nl);  // a NaN lights, as it did
    if (!any_lane(lit)) continue;
    const Vec3<T> r = (splat<T>(2) * nl) * n - L;  // L mirrored about N
    const T spec = splat<T>(m.specular) * specular_power(max_lanes(dot(r, v), splat<T>(0)), m.shininess);
    const T diffuse = splat<T>(m.diffuse) * nl;
    const Vec3<T> added = {c.x + (diffuse * albedo.x + spec) * l.color.x, c.y + (diffuse * albedo.y + spec) * l.color.y,
                           c.z + (diffuse * albedo.z + spec) * l.color.z};
    c = select3(lit, added, c);
  }
  const T one = splat<T>(1);
  return {min_lanes(c.x, one), min_lanes(c.y, one), min_lanes(c.z, one)};
}

inline glm::vec3 phong(const glm::vec3& p, const glm::vec3& n, const glm::vec3& albedo, const Material& m,
                       const Lights& lights) {
  const Vec3<float> c = phong<float>({p.x, p.y, p.z}, {n.x, n.y, n.z}, {albedo.x, albedo.y, albedo.z}, m, lights);
  return {c.x, c.y, c.z};
}

}  // namespace easel
