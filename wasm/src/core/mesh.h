// A mesh as it enters the pipeline: flat arrays, never an object per vertex.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace easel {

// Texture coordinates larger than this keep less than 1/16 of a turn of precision
// in a float, and blending two of them on a clip edge can overflow: refused where
// meshes enter (house rule 4).
constexpr float kMaxTextureCoordinate = 1e6f;

// The index of the first texture coordinate beyond kMaxTextureCoordinate, or -1.
inline long first_uv_out_of_range(const std::vector<float>& uvs) {
  for (size_t i = 0; i < uvs.size(); ++i)
    if (!(uvs[i] >= -kMaxTextureCoordinate && uvs[i] <= kMaxTextureCoordinate)) return long(i);
  return -1;
}

struct Mesh {
  std::vector<float> positions;   // x y z per vertex
  std::vector<float> normals;     // empty, or x y z per vertex (unit length)
  std::vector<float> colors;      // empty, or r g b per vertex in [0, 1]
  std::vector<float> uvs;         // empty, or u v per vertex
  std::vector<uint32_t> indices;  // three per triangle, counter-clockwise seen from outside

  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace easel
