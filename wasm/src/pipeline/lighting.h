// The Phong lighting model shared by the view stage (flat, Gouraud: per face or
// vertex) and the raster stage (Phong, bump: per pixel). Everything in view space.
#pragma once
#include <cmath>

#include <glm/glm.hpp>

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
inline glm::vec3 direction_or(const glm::vec3& d, const glm::vec3& otherwise) {
  float len2 = glm::dot(d, d);
  return len2 > 0 && std::isfinite(len2) ? d / std::sqrt(len2) : otherwise;
}

// I = ka*albedo + sum over lights of (kd*max(N.L,0)*albedo + ks*max(R.V,0)^n) * light colour.
// p is the view-space point (the eye is at the origin), n a unit normal.
inline glm::vec3 phong(const glm::vec3& p, const glm::vec3& n, const glm::vec3& albedo, const Material& m,
                       const Lights& lights) {
  glm::vec3 v = direction_or(-p, glm::vec3(0, 0, 1));  // towards the eye
  glm::vec3 c = m.ambient * albedo;
  for (int i = 0; i < lights.count; ++i) {
    const Light& l = lights.light[i];
    // A point light at the surface point itself lights it head on.
    glm::vec3 L = l.kind == LightKind::Directional ? l.vector : direction_or(l.vector - p, n);
    float nl = glm::dot(n, L);
    if (nl <= 0) continue;
    glm::vec3 r = 2.0f * nl * n - L;  // L mirrored about N
    float rv = glm::max(glm::dot(r, v), 0.0f);
    c += (m.diffuse * nl * albedo + m.specular * glm::pow(rv, m.shininess)) * l.color;
  }
  return glm::min(c, glm::vec3(1.0f));
}

}  // namespace easel
