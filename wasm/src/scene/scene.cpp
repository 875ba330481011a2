#include "scene/scene.h"

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

namespace easel {

namespace {

glm::mat4 rotate_xyz(const glm::vec3& degrees) {
  glm::mat4 r(1.0f);
  // Applied to a point in the order x, then y, then z: R = Rz * Ry * Rx.
  r = glm::rotate(r, glm::radians(degrees.z), glm::vec3(0, 0, 1));
  r = glm::rotate(r, glm::radians(degrees.y), glm::vec3(0, 1, 0));
  r = glm::rotate(r, glm::radians(degrees.x), glm::vec3(1, 0, 0));
  return r;
}

Bounds mesh_bounds(const Mesh& mesh, const glm::mat4& m) {
  Bounds b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (size_t i = 0; i < mesh.positions.size(); i += 3) {
    glm::vec3 p = glm::vec3(m * glm::vec4(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2], 1));
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

// The same mesh under the same transforms, to the bit.
bool same_placement(const std::vector<SceneObject>& a, const std::vector<SceneObject>& b) {
  static_assert(sizeof(SceneObject) == sizeof(uint32_t) + 15 * sizeof(float), "no padding to compare");
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(SceneObject)) == 0);
}

}  // namespace

glm::mat4 ObjectTransform::matrix() const {
  return glm::translate(glm::mat4(1.0f), translate) * rotate_xyz(rotate) * glm::scale(glm::mat4(1.0f), scale);
}

glm::mat4 WorldTransform::matrix() const { return glm::translate(glm::mat4(1.0f), translate) * rotate_xyz(rotate); }

Lights default_lights() {
  Lights l;
  l.count = 2;
  l.light[0] = {LightKind::Directional, glm::normalize(glm::vec3(-0.4f, 0.7f, 0.6f)), glm::vec3(0.9f, 0.88f, 0.82f)};
  l.light[1] = {LightKind::Point, glm::vec3(3.0f, 1.0f, 4.0f), glm::vec3(0.35f, 0.38f, 0.45f)};
  return l;
}

void Scene::setSingle(Mesh&& mesh) {
  meshes.clear();
  meshes.push_back(std::move(mesh));
  objects.assign(1, SceneObject{});
  if (lights.count == 0) lights = default_lights();
  // Centre the model at the origin so that the orbit camera turns about it.
  Bounds b = mesh_bounds(meshes[0], glm::mat4(1.0f));
  if (!meshes[0].positions.empty()) objects[0].object.translate = -b.center();
  touch();
}

bool Scene::hasColors() const {
  return !objects.empty() && std::all_of(objects.begin(), objects.end(),
                                         [&](const SceneObject& o) { return !meshes[o.mesh].colors.empty(); });
}

Bounds Scene::worldBounds() const {
  if (boundsVersion_ == version && same_placement(objects, boundsPlaced_)) return bounds_;
  boundsVersion_ = version;
  boundsPlaced_ = objects;
  Bounds all{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const SceneObject& o : objects) {
    Bounds b = mesh_bounds(meshes[o.mesh], o.world.matrix() * o.object.matrix());
    all.min = glm::min(all.min, b.min);
    all.max = glm::max(all.max, b.max);
  }
  bounds_ = all.min.x > all.max.x ? Bounds{} : all;
  return bounds_;
}

}  // namespace easel
