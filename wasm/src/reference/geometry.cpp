// The reference renderer's object, world and view stages, in double. The inputs
// are the pipeline's: the triangle list the scene assembles (the model's float
// positions, normals, uvs, tangents), the scene's transform parameters and the
// camera's float numbers; from there on every step is in double.
#include "reference/geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "pipeline/camera.h"
#include "reference/shade.h"
#include "scene/scene.h"

namespace easel {
namespace reference {

namespace {

glm::dvec3 d3(const float* a) { return glm::dvec3(a[0], a[1], a[2]); }

// R = Rz * Ry * Rx: a point turns about x first (scene/scene.cpp).
glm::dmat4 rotate_xyz(const glm::vec3& degrees) {
  const glm::dmat4 I(1.0);
  return glm::rotate(I, glm::radians(double(degrees.z)), glm::dvec3(0, 0, 1)) *
         glm::rotate(I, glm::radians(double(degrees.y)), glm::dvec3(0, 1, 0)) *
         glm::rotate(I, glm::radians(double(degrees.x)), glm::dvec3(1, 0, 0));
}

glm::dmat4 object_matrix(const ObjectTransform& t) {
  const glm::dmat4 I(1.0);
  return glm::translate(I, glm::dvec3(t.translate)) * rotate_xyz(t.rotate) * glm::scale(I, glm::dvec3(t.scale));
}

glm::dmat4 world_matrix(const WorldTransform& t) {
  return glm::translate(glm::dmat4(1.0), glm::dvec3(t.translate)) * rotate_xyz(t.rotate);
}

// Normals turn by the cofactor matrix (the inverse transpose times det M), which
// stays defined under a zero scale; a mirror keeps them pointing out.
glm::dmat3 normal_matrix(const glm::dmat3& m) {
  const glm::dmat3 cofactor(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
  return glm::determinant(m) < 0 ? -cofactor : cofactor;
}

glm::dvec3 unit_or_zero(const glm::dvec3& d) {
  const double len2 = glm::dot(d, d);
  return len2 > 0 && std::isfinite(len2) ? d / std::sqrt(len2) : glm::dvec3(0.0);
}

glm::dmat4 projection(const Camera& c, double aspect) {
  if (c.projection == Projection::Perspective)
    return glm::perspective(glm::radians(double(c.fovY)), aspect, double(c.near), double(c.far));
  double h = c.orthoHeight;
  if (h <= 0) h = 2 * glm::length(d3(c.target) - d3(c.eye)) * std::tan(glm::radians(double(c.fovY)) / 2);
  return glm::ortho(-h * aspect / 2, h * aspect / 2, -h / 2, h / 2, double(c.near), double(c.far));
}

uint32_t needed_streams(const Options& o) {
  uint32_t s = kPosition;
  if (o.debug == Debug::Normals || (o.shading != Shading::Flat && o.shading != Shading::Wireframe)) s |= kNormal;
  if (o.shading == Shading::Textured || o.shading == Shading::Bump) s |= kUV;
  if (o.shading == Shading::Bump) s |= kTangent | kNormal;
  return s;
}

void set_lighting(const Scene& scene, Frame& f) {
  const easel::Material& m = scene.material;
  f.material = {glm::dvec3(m.albedo), m.ambient, m.diffuse, m.specular, m.shininess};
  f.lights.clear();
  const glm::dmat3 rotation(f.view);
  for (int i = 0; i < scene.lights.count; ++i) {
    const easel::Light& l = scene.lights.light[i];
    const bool point = l.kind == LightKind::Point;
    glm::dvec3 v = point ? glm::dvec3(f.view * glm::dvec4(glm::dvec3(l.vector), 1.0))
                         : glm::normalize(rotation * glm::dvec3(l.vector));
    f.lights.push_back({point, v, glm::dvec3(l.color)});
  }
}

// Every list vertex to view space, object by object.
void transform_vertices(const Scene& scene, const TriangleList& list, Frame& f) {
  f.vertices.assign(list.vertexCount(), Vertex{});
  f.listVertices = list.vertexCount();
  for (size_t i = 0; i < list.objects.size(); ++i) {
    const ObjectRange& r = list.objects[i];
    const glm::dmat4 O = object_matrix(scene.objects[i].object), W = world_matrix(scene.objects[i].world);
    const glm::dmat4 M = f.view * W * O;
    const glm::dmat3 rigid = glm::dmat3(f.view) * glm::dmat3(W);
    const glm::dmat3 N = rigid * normal_matrix(glm::dmat3(O)), T = rigid * glm::dmat3(O);
    for (uint32_t v = r.firstVertex; v < r.firstVertex + r.vertexCount; ++v) {
      Vertex& x = f.vertices[v];
      x.pos = glm::dvec3(M * glm::dvec4(d3(&list.positions[3 * v]), 1.0));
      if (!list.normals.empty()) x.nrm = unit_or_zero(N * d3(&list.normals[3 * v]));
      if (!list.tangents.empty()) x.tan = unit_or_zero(T * d3(&list.tangents[3 * v]));
      if (!list.uvs.empty()) x.uv = glm::dvec2(list.uvs[2 * v], list.uvs[2 * v + 1]);
      if (f.modelColors) x.col = d3(&list.colors[3 * v]);
    }
  }
}

// A front face winds counter-clockwise seen from the eye (pipeline/view.cpp).
bool front_facing(const glm::dvec3& p0, const glm::dvec3& n, Projection projection) {
  return projection == Projection::Perspective ? glm::dot(n, p0) < 0 : n.z > 0;
}

glm::dvec3 face_normal(const Frame& f, uint32_t t) {
  const glm::dvec3 p0 = f.vertices[f.indices[3 * t]].pos;
  return glm::cross(f.vertices[f.indices[3 * t + 1]].pos - p0, f.vertices[f.indices[3 * t + 2]].pos - p0);
}

void cull(Frame& f) {
  const uint32_t T = uint32_t(f.indices.size() / 3);
  f.visible.clear();
  for (uint32_t t = 0; t < T; ++t)
    if (!f.options.cull ||
        front_facing(f.vertices[f.indices[3 * t]].pos, face_normal(f, t), f.options.camera.projection))
      f.visible.push_back(t);
}

// Flat: lit once at the centroid, with the face normal turned towards the eye.
void light_faces(Frame& f) {
  f.faceColor.assign(f.indices.size() / 3, glm::dvec3(0.0));
  for (uint32_t t : f.visible) {
    const Vertex &a = f.vertices[f.indices[3 * t]], &b = f.vertices[f.indices[3 * t + 1]],
                 &c = f.vertices[f.indices[3 * t + 2]];
    const glm::dvec3 albedo = f.modelColors ? (a.col + b.col + c.col) / 3.0 : f.material.albedo;
    glm::dvec3 n = face_normal(f, t);
    const double len = glm::length(n);
    if (!(len > 0)) {  // a zero-area face has no normal to light
      f.faceColor[t] = f.material.ambient * albedo;
      continue;
    }
    n /= len;
    if (!front_facing(a.pos, n, f.options.camera.projection)) n = -n;
    f.faceColor[t] = phong((a.pos + b.pos + c.pos) / 3.0, n, albedo, f);
  }
}

// Gouraud and textured: lit per vertex; textured lights a white albedo.
void light_vertices(Frame& f) {
  const glm::dvec3 albedo = f.options.shading == Shading::Textured ? glm::dvec3(1.0) : f.material.albedo;
  for (Vertex& v : f.vertices) v.col = phong(v.pos, v.nrm, f.modelColors ? v.col : albedo, f);
}

}  // namespace

void build_frame(const Scene& scene, const Options& options, Frame& f) {
  f.options = options;
  f.options.camera = fitted_camera(scene, options);  // the very planes the pipeline draws with
  f.width = options.width;
  f.height = options.height;
  const Camera& c = f.options.camera;
  f.view = glm::lookAt(d3(c.eye), d3(c.target), d3(c.up));
  f.proj = projection(c, double(f.width) / double(f.height));
  set_lighting(scene, f);
  f.texture = scene.texture.empty() ? nullptr : &scene.texture;
  f.heightMap = scene.heightMap.empty() ? nullptr : scene.heightMap.data();

  TriangleList list;  // the same list the pipeline assembles, built afresh
  list.assemble(scene, needed_streams(options));
  f.modelColors = list.hasColors() && options.shading != Shading::Wireframe;
  f.indices.assign(list.indices.begin(), list.indices.end());
  transform_vertices(scene, list, f);
  cull(f);
  if (options.shading == Shading::Flat) light_faces(f);
  if (options.shading == Shading::Gouraud || options.shading == Shading::Textured) light_vertices(f);
  for (Vertex& v : f.vertices) v.clip = f.proj * glm::dvec4(v.pos, 1.0);
}

}  // namespace reference
}  // namespace easel
