#include "pipeline/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene.h"

namespace easel {

namespace {
glm::vec3 vec(const float* a) { return {a[0], a[1], a[2]}; }
}  // namespace

glm::mat4 view_matrix(const Camera& c) { return glm::lookAt(vec(c.eye), vec(c.target), vec(c.up)); }

glm::mat4 projection_matrix(const Camera& c, float aspect) {
  if (c.projection == Projection::Perspective) return glm::perspective(glm::radians(c.fovY), aspect, c.near, c.far);
  float h = c.orthoHeight;
  if (h <= 0) h = 2 * glm::length(vec(c.target) - vec(c.eye)) * std::tan(glm::radians(c.fovY) / 2);
  return glm::ortho(-h * aspect / 2, h * aspect / 2, -h / 2, h / 2, c.near, c.far);
}

Camera fitted_camera(const Scene& scene, const Options& options) {
  Camera c = options.camera;
  if (c.near > 0 && c.far > c.near) return c;
  Bounds b = scene.worldBounds();
  float r = std::max(b.radius(), 1e-30f);
  float d = glm::length(vec(c.eye) - b.center());
  c.far = (d + r) * 1.01f;
  // A near plane too close wastes depth precision; inside the bounds keep a small one.
  c.near = std::max(d - r, 0.0f) * 0.99f;
  c.near = std::max(c.near, c.far * 1e-4f);
  return c;
}

void set_frame_constants(Frame& f) {
  const Options& o = *f.options;
  f.viewMatrix = view_matrix(o.camera);
  f.projMatrix = projection_matrix(o.camera, float(o.width) / float(o.height));
  // Reversed perspective depth is 1 - (z/w + 1) / 2 = n f / ((f - n) w) - n / (f - n),
  // 1 at w = n and 0 at w = f. From projMatrix it would be (1 + P22) / 2 - P32 / (2w),
  // but 1 + P22 in float keeps only a few bits of n / (f - n) (1e-6 with near 0.01
  // and far 10^4), so the constants are worked out from near and far in double.
  const double n = o.camera.near, far = o.camera.far;
  f.reversedScale = float(n * far / (far - n));
  f.reversedOffset = float(n / (far - n));
  for (int i = 0; i < f.lights.count; ++i) {
    Light& l = f.lights.light[i];
    l.vector = l.kind == LightKind::Directional ? glm::normalize(glm::mat3(f.viewMatrix) * l.vector)
                                                : glm::vec3(f.viewMatrix * glm::vec4(l.vector, 1.0f));
  }
}

}  // namespace easel
