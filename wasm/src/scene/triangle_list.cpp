// Assembles the scene's objects into one triangle list (the paper's
// PipeLineTriangleList). Derived streams (normals, uvs, tangents) are computed
// only when a stage asks for them, and kept while the scene is unchanged.
#include <algorithm>
#include <cmath>

#include "scene/scene.h"

namespace easel {

namespace {

glm::vec3 load3(const float* a, uint32_t i) { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }

void store3(float* a, uint32_t i, const glm::vec3& v) {
  a[3 * i] = v.x;
  a[3 * i + 1] = v.y;
  a[3 * i + 2] = v.z;
}

template <class Fill>
void gather(const Scene& scene, Stream<float>& out, int width, Fill fill) {
  size_t total = 0;
  for (const SceneObject& o : scene.objects) total += scene.meshes[o.mesh].vertexCount();
  out.resize(total * width);
  size_t at = 0;
  for (const SceneObject& o : scene.objects) {
    const Mesh& mesh = scene.meshes[o.mesh];
    fill(mesh, out.data() + at);
    at += mesh.vertexCount() * width;
  }
}

// Where a mesh has no texture coordinates: a spherical projection about its centre.
void spherical_uvs(const Mesh& mesh, float* out) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    lo = glm::min(lo, load3(mesh.positions.data(), v));
    hi = glm::max(hi, load3(mesh.positions.data(), v));
  }
  glm::vec3 c = 0.5f * (lo + hi);
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    glm::vec3 d = load3(mesh.positions.data(), v) - c;
    float r = glm::length(d);
    out[2 * v] = 0.5f + std::atan2(d.z, d.x) / (2 * float(M_PI));
    out[2 * v + 1] = r > 0 ? std::acos(glm::clamp(d.y / r, -1.0f, 1.0f)) / float(M_PI) : 0.5f;
  }
}

// Per-vertex tangents along +u, from each triangle's uv gradient (Lengyel's method),
// made orthogonal to the normal. A vertex with no usable gradient gets any vector
// orthogonal to its normal.
void tangents_from_uvs(const float* p, const float* n, const float* uv, const uint32_t* idx, uint32_t triangles,
                       uint32_t vertices, float* out) {
  std::fill(out, out + 3 * vertices, 0.0f);
  for (uint32_t t = 0; t < triangles; ++t) {
    uint32_t a = idx[3 * t], b = idx[3 * t + 1], c = idx[3 * t + 2];
    glm::vec3 e1 = load3(p, b) - load3(p, a), e2 = load3(p, c) - load3(p, a);
    float du1 = uv[2 * b] - uv[2 * a], dv1 = uv[2 * b + 1] - uv[2 * a + 1];
    float du2 = uv[2 * c] - uv[2 * a], dv2 = uv[2 * c + 1] - uv[2 * a + 1];
    float det = du1 * dv2 - du2 * dv1;
    if (!(std::fabs(det) >= 1e-20f)) continue;  // no usable gradient (or not a number)
    glm::vec3 tangent = (e1 * dv2 - e2 * dv1) / det;
    for (uint32_t v : {a, b, c}) store3(out, v, load3(out, v) + tangent);
  }
  for (uint32_t v = 0; v < vertices; ++v) {
    glm::vec3 nv = load3(n, v), t = load3(out, v);
    t -= nv * glm::dot(nv, t);  // Gram-Schmidt against the normal
    if (glm::dot(t, t) < 1e-24f)
      t = std::fabs(nv.x) < 0.9f ? glm::cross(nv, glm::vec3(1, 0, 0)) : glm::cross(nv, glm::vec3(0, 1, 0));
    store3(out, v, glm::normalize(t));
  }
}

}  // namespace

void average_normals(const std::vector<float>& positions, const std::vector<uint32_t>& indices,
                     std::vector<float>& normals) {
  const uint32_t vertices = uint32_t(positions.size() / 3);
  normals.assign(positions.size(), 0.0f);
  for (size_t t = 0; t < indices.size(); t += 3) {
    uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    // The cross product's length is twice the area: larger faces weigh more.
    glm::vec3 n = glm::cross(load3(positions.data(), b) - load3(positions.data(), a),
                             load3(positions.data(), c) - load3(positions.data(), a));
    for (uint32_t v : {a, b, c}) store3(normals.data(), v, load3(normals.data(), v) + n);
  }
  for (uint32_t v = 0; v < vertices; ++v) {
    glm::vec3 n = load3(normals.data(), v);
    float len = glm::length(n);
    store3(normals.data(), v, len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1));
  }
}

void TriangleList::assemble(const Scene& scene, uint32_t streams) {
  const bool rebuilt = builtVersion_ != scene.version;
  if (rebuilt) {
    builtStreams_ = 0;
    gather(scene, positions, 3,
           [](const Mesh& m, float* out) { std::copy(m.positions.begin(), m.positions.end(), out); });
    size_t triangles = 0;
    for (const SceneObject& o : scene.objects) triangles += scene.meshes[o.mesh].triangleCount();
    indices.resize(triangles * 3);
    uint32_t base = 0;
    uint32_t* dst = indices.data();
    for (const SceneObject& o : scene.objects) {
      const Mesh& m = scene.meshes[o.mesh];
      dst = std::transform(m.indices.begin(), m.indices.end(), dst, [base](uint32_t i) { return i + base; });
      base += uint32_t(m.vertexCount());
    }
    if (scene.hasColors())
      gather(scene, colors, 3, [](const Mesh& m, float* out) { std::copy(m.colors.begin(), m.colors.end(), out); });
    else colors.clear();
    builtVersion_ = scene.version;
  }
  if (streams & kTangent) streams |= kNormal | kUV;  // tangents are built from both
  if ((streams & kNormal) && !(builtStreams_ & kNormal)) {
    gather(scene, normals, 3, [](const Mesh& m, float* out) {
      if (!m.normals.empty()) {
        std::copy(m.normals.begin(), m.normals.end(), out);
        return;
      }
      std::vector<float> n;  // only when the scene changes or normals are first asked for
      average_normals(m.positions, m.indices, n);
      std::copy(n.begin(), n.end(), out);
    });
  }
  if ((streams & kUV) && !(builtStreams_ & kUV)) {
    gather(scene, uvs, 2, [](const Mesh& m, float* out) {
      if (!m.uvs.empty()) std::copy(m.uvs.begin(), m.uvs.end(), out);
      else spherical_uvs(m, out);
    });
  }
  if ((streams & kTangent) && !(builtStreams_ & kTangent)) {
    tangents.resize(positions.size());
    tangents_from_uvs(positions.data(), normals.data(), uvs.data(), indices.data(), triangleCount(), vertexCount(),
                      tangents.data());
  }
  builtStreams_ |= streams & (kNormal | kUV | kTangent);
  // Release what no active stage reads, so the heap holds only what the scene needs.
  if (!(streams & kNormal)) {
    Stream<float>().swap(normals);
    builtStreams_ &= ~kNormal;
  }
  if (!(streams & kUV)) {
    Stream<float>().swap(uvs);
    builtStreams_ &= ~kUV;
  }
  if (!(streams & kTangent)) {
    Stream<float>().swap(tangents);
    builtStreams_ &= ~kTangent;
  }

  objects.resize(scene.objects.size());
  uint32_t first = 0;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    uint32_t count = uint32_t(scene.meshes[o.mesh].vertexCount());
    objects[i] = ObjectRange{first, count, o.object.matrix(), o.world.matrix()};
    first += count;
  }
}

}  // namespace easel
