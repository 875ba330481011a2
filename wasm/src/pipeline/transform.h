// Transforms over whole vertex streams: the inner loops of the object, world and
// view stages.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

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

// d = normalize(M * d) for directions (normals take the inverse transpose of the
// point transform, tangents the transform itself). A zero vector stays zero.
inline void transform_directions(const float* in, float* out, uint32_t first, uint32_t count, const glm::mat3& m) {
  for (uint32_t v = first; v < first + count; ++v) {
    const float* d = in + 3 * v;
    glm::vec3 q = m * glm::vec3(d[0], d[1], d[2]);
    float len2 = glm::dot(q, q);
    q = len2 > 0 ? q * (1.0f / glm::sqrt(len2)) : q;
    out[3 * v] = q.x;
    out[3 * v + 1] = q.y;
    out[3 * v + 2] = q.z;
  }
}

inline glm::mat3 normal_matrix(const glm::mat4& m) { return glm::transpose(glm::inverse(glm::mat3(m))); }

}  // namespace easel
