// The view stage: the camera transform, back-face culling, the painter's sort and
// per-face or per-vertex lighting (A4, A8). The eye sits at the origin looking
// down -z afterwards.
#include <algorithm>
#include <cstring>

#include "pipeline/runs.h"
#include "pipeline/stages.h"
#include "pipeline/transform.h"
#include "scene/scene.h"

namespace easel {

namespace {

// Seen from the eye, a front face winds counter-clockwise: its normal points back
// towards the eye. Perspective: the eye is at the origin; orthographic: along +z.
template <class T>
auto front_facing(const Vec3<T>& p0, const Vec3<T>& n, Projection projection) {
  return projection == Projection::Perspective ? dot(n, p0) < splat<T>(0) : n.z > splat<T>(0);
}

// The unnormalised normal of the face with corners p0, p1, p2 (counter-clockwise).
template <class T>
Vec3<T> face_normal(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2) {
  return cross(p1 - p0, p2 - p0);
}

// The triangles that face the eye, in list order. Each run of triangles keeps its
// own where it starts in `visible`; the runs' lists are then closed up in order.
void cull(Frame& f) {
  const uint32_t* idx = f.list->indices.data();
  const uint32_t T = f.list->triangleCount();
  f.visible.resize(T);
  uint32_t* visible = f.visible.data();
  if (!f.options->cull) {
    for (uint32_t t = 0; t < T; ++t) visible[t] = t;
    return;
  }
  const Projection projection = f.options->camera.projection;
  const float* p = f.position.data();
  const Runs runs(f, 0, T);
  uint32_t kept[kMaxThreads];
  runs.each([&](Run r) {
    uint32_t n = 0;
    for (uint32_t t = r.first; t < r.first + r.count; ++t) {
      const Vec3<float> p0 = load3<float>(p, idx[3 * t]);
      const Vec3<float> normal = face_normal(p0, load3<float>(p, idx[3 * t + 1]), load3<float>(p, idx[3 * t + 2]));
      // Kept by counting it, not by a branch: which way a face of a dense mesh turns
      // is a coin toss, and a branch on it is mispredicted half the time.
      visible[r.first + n] = t;
      n += front_facing(p0, normal, projection);
    }
    kept[r.index] = n;
  });
  uint32_t total = kept[0];
  for (int i = 1; i < runs.size(); ++i) {
    std::memmove(visible + total, visible + runs[i].first, kept[i] * sizeof(uint32_t));
    total += kept[i];
  }
  f.visible.resize(total);
}

// Floats ordered as unsigned integers: flip all bits of negatives, the sign of the rest.
uint32_t orderable(float x) {
  uint32_t u;
  std::memcpy(&u, &x, 4);
  return (u & 0x80000000u) ? ~u : u | 0x80000000u;
}

// Painter's algorithm: farthest first, by the centroid's depth (view z is negative
// in front of the eye, so ascending z is back to front).
void painter_sort(Frame& f) {
  const uint32_t* idx = f.list->indices.data();
  f.sortKeys.resize(f.visible.size());
  for (size_t i = 0; i < f.visible.size(); ++i) {
    uint32_t t = f.visible[i];
    float z = f.position[3 * idx[3 * t] + 2] + f.position[3 * idx[3 * t + 1] + 2] + f.position[3 * idx[3 * t + 2] + 2];
    f.sortKeys[i] = uint64_t(orderable(z)) << 32 | t;
  }
  std::sort(f.sortKeys.begin(), f.sortKeys.end());
  for (size_t i = 0; i < f.visible.size(); ++i) f.visible[i] = uint32_t(f.sortKeys[i]);
}

// Flat shading: one colour per face, lit at its centroid, four faces at a time.
// Faces seen from behind (culling off) are lit from the side the eye sees; a
// zero-area face has no normal to light and gets the ambient term.
void light_faces(Frame& f) {
  const uint32_t* idx = f.list->indices.data();
  const bool modelColors = f.list->hasColors();
  f.faceColor.resize(3 * size_t(f.list->triangleCount()));
  const float *p = f.position.data(), *color = f.color.data();
  float* out = f.faceColor.data();
  const uint32_t* visible = f.visible.data();
  const Material material = f.material;
  const Lights lights = f.lights;
  const Projection projection = f.options->camera.projection;
  for_vertices_in_runs(f, 0, uint32_t(f.visible.size()), [=](auto lanes, uint32_t i) {
    using T = decltype(lanes);
    uint32_t corner[3][4];
    for (int k = 0; k < int(sizeof(T) / sizeof(float)); ++k)
      for (int c = 0; c < 3; ++c) corner[c][k] = idx[3 * visible[i + k] + c];
    const Vec3<T> p0 = gather3(p, corner[0], T{}), p1 = gather3(p, corner[1], T{}), p2 = gather3(p, corner[2], T{});
    const Vec3<T> n = face_normal(p0, p1, p2);
    const T len = sqrt_lanes(dot(n, n));
    const T third = splat<T>(3);
    const Vec3<T> centroid = (p0 + p1 + p2) / third;
    const Vec3<T> albedo =
        modelColors
            ? (gather3(color, corner[0], T{}) + gather3(color, corner[1], T{}) + gather3(color, corner[2], T{})) / third
            : splat3<T>(material.albedo.x, material.albedo.y, material.albedo.z);
    const Vec3<T> unit = n / len;
    const Vec3<T> toEye = select3(front_facing(p0, unit, projection), unit, -unit);
    const Vec3<T> rgb = select3(len > splat<T>(0), phong(centroid, toEye, albedo, material, lights),
                                splat<T>(material.ambient) * albedo);
    for (int k = 0; k < int(sizeof(T) / sizeof(float)); ++k) store3(out, visible[i + k], lane(rgb, k));
  });
}

// Gouraud and textured: lit once per vertex, four at a time, interpolated by the
// raster stage. Textured modulates the texture by white light, so its albedo is 1.
void light_vertices(Frame& f) {
  const bool modelColors = f.list->hasColors();
  const glm::vec3 albedo = f.options->shading == Shading::Textured ? glm::vec3(1.0f) : f.material.albedo;
  const float *p = f.position.data(), *n = f.normal.data();
  float* color = f.color.data();
  const Material material = f.material;
  const Lights lights = f.lights;
  for_vertices_in_runs(f, 0, f.vertexCount(), [=](auto lanes, uint32_t v) {
    using T = decltype(lanes);
    const Vec3<T> a = modelColors ? load3<T>(color, v) : splat3<T>(albedo.x, albedo.y, albedo.z);
    store3(color, v, phong(load3<T>(p, v), load3<T>(n, v), a, material, lights));
  });
}

// What the view stage does after the camera transform.
void cull_and_light(Frame& f) {
  cull(f);
  const Shading s = f.options->shading;
  // Without a z-buffer the draw order decides what is in front. Wireframe and the
  // overdraw view draw every fragment anyway.
  if (!f.target.depth && s != Shading::Wireframe && !f.target.overdraw) painter_sort(f);

  if (s == Shading::Flat) light_faces(f);
  else if (s == Shading::Gouraud || s == Shading::Textured) light_vertices(f);
  if (s != Shading::Flat) f.faceColor.clear();
}

}  // namespace

void stage_view(Frame& f) {
  const uint32_t V = f.vertexCount();
  const glm::mat3 rotation(f.viewMatrix);
  const Camera& c = f.options->camera;
  const glm::vec3 eye(c.eye[0], c.eye[1], c.eye[2]);
  Runs(f, 0, V).each([&](Run r) {
    transform_points_from(f.position.data(), f.position.data(), r.first, r.count, eye, rotation);
    if (!f.normal.empty()) transform_directions(f.normal.data(), f.normal.data(), r.first, r.count, rotation);
    if (!f.tangent.empty()) transform_directions(f.tangent.data(), f.tangent.data(), r.first, r.count, rotation);
  });
  cull_and_light(f);
}

// p_view = R (W O p - eye) = (R W O) p + R (t - eye), with W O's translation t and
// the eye subtracted in double: far from the origin (t and the eye at 10^6, where a
// float's step is 1/16) they cancel exactly, and what is rounded to float is the
// small offset from the eye. Each vertex is then transformed once, in float, from
// object space, where its coordinates are small: three float stages round the
// world position at 10^6 to 1/32 unit first. Normals take R W N(O) and tangents
// R W O, composed in double likewise.
void stage_model_view(Frame& f) {
  const Camera& c = f.options->camera;
  const glm::dvec3 eye(c.eye[0], c.eye[1], c.eye[2]);
  const glm::dmat3 view{glm::mat3(f.viewMatrix)};
  for (const ObjectRange& o : f.list->objects) {
    const glm::dmat4 placed = glm::dmat4(o.world) * glm::dmat4(o.object);
    glm::mat4 m{glm::mat3(view * glm::dmat3(placed))};
    m[3] = glm::vec4(glm::vec3(view * (glm::dvec3(placed[3]) - eye)), 1.0f);
    const glm::dmat3 turn = view * glm::dmat3(glm::mat3(o.world));
    const glm::dmat3 object{glm::mat3(o.object)};
    transform_object(f, list_vertices(f), o, m, glm::mat3(turn * normal_matrix(object)), glm::mat3(turn * object));
  }
  cull_and_light(f);
}

}  // namespace easel
