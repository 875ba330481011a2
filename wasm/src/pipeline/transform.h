// Transforms over whole vertex streams: the inner loops of the object, world and
// view stages.
#pragma once
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "pipeline/frame.h"
#include "pipeline/runs.h"
#include "scene/scene.h"

namespace easel {

// p = M * (p, 1) for vertices [first, first + count) of an xyz stream.
inline void transform_points(const float* in, float* out, uint32_t first, uint32_t count, const glm::mat4& m) {
  for (uint32_t v = first; v < first + count; ++v) {
    const float* p = in + 3 * v;
    glm::vec4 q = m * glm::vec4(p[0], p[1], p[2], 1.0f);
    out[3 * v] = q.x;
    out[3 * v + 1] = q.y;
    out[3 * v + 2] = q.z;
  }
}

// p = R * (p - origin): a rigid transform written as a move, then a turn. Far from
// the world's origin the 4x4 form R p + t subtracts two large numbers after the
// turn has rounded them: at 10^6 units, where a float's step is 1/16, every vertex
// lands up to 1/32 unit off, and somewhere else whenever R changes by a hair. The
// difference of two floats within a factor of 2 of each other is exact (Sterbenz),
// so near the origin given (the eye) the move loses nothing and the turn acts on
// small numbers.
inline void transform_points_from(const float* in, float* out, uint32_t first, uint32_t count, const glm::vec3& origin,
                                  const glm::mat3& r) {
  for (uint32_t v = first; v < first + count; ++v) {
    const float* p = in + 3 * v;
    glm::vec3 q = r * (glm::vec3(p[0], p[1], p[2]) - origin);
    out[3 * v] = q.x;
    out[3 * v + 1] = q.y;
    out[3 * v + 2] = q.z;
  }
}

// d = normalize(M * d) for directions (normals take normal_matrix of the point
// transform, tangents the transform itself). A zero vector stays zero.
inline void transform_directions(const float* in, float* out, uint32_t first, uint32_t count, const glm::mat3& m) {
  for (uint32_t v = first; v < first + count; ++v) {
    const float* d = in + 3 * v;
    glm::vec3 q = m * glm::vec3(d[0], d[1], d[2]);
    float len2 = glm::dot(q, q);
    q = len2 > 0 && std::isfinite(len2) ? q * (1.0f / glm::sqrt(len2)) : glm::vec3(0.0f);
    out[3 * v] = q.x;
    out[3 * v + 1] = q.y;
    out[3 * v + 2] = q.z;
  }
}

// Normals turn by the inverse transpose of M, which is the cofactor matrix of M
// divided by det M. The cofactor matrix needs no division, so it stays defined
// when a scale of 0 flattens the object (a flattened sphere keeps normals along the
// axis it was flattened on); the sign of det M keeps mirrored normals pointing out.
template <class T>
glm::mat<3, 3, T> normal_matrix(const glm::mat<3, 3, T>& m) {
  const glm::mat<3, 3, T> cofactor(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
  return glm::determinant(m) < 0 ? -cofactor : cofactor;
}

// Where a transform reads its vertices: the frame's own streams (in place), or the
// triangle list's, in object space. Null where the source has no such stream.
struct VertexSource {
  const float *position, *normal, *tangent;
};
inline VertexSource frame_vertices(const Frame& f) {
  return {data_or_null(f.position), data_or_null(f.normal), data_or_null(f.tangent)};
}
inline VertexSource list_vertices(const Frame& f) {
  return {data_or_null(f.list->positions), data_or_null(f.list->normals), data_or_null(f.list->tangents)};
}

// One object's vertices [o.firstVertex, + o.vertexCount) from `in` into the frame's
// position, normal and tangent streams: points by m, normals by normals, tangents by
// tangents, in runs on the frame's threads. A stream the frame has and the source
// lacks (one the page grew that no stage of the frame needs) is left as it is.
inline void transform_object(Frame& f, const VertexSource& in, const ObjectRange& o, const glm::mat4& m,
                             const glm::mat3& normals, const glm::mat3& tangents) {
  Runs(f, o.firstVertex, o.vertexCount).each([&](Run r) {
    transform_points(in.position, f.position.data(), r.first, r.count, m);
    if (in.normal && !f.normal.empty()) transform_directions(in.normal, f.normal.data(), r.first, r.count, normals);
    if (in.tangent && !f.tangent.empty())
      transform_directions(in.tangent, f.tangent.data(), r.first, r.count, tangents);
  });
}

}  // namespace easel
