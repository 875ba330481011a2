// A mesh as it enters the pipeline: flat arrays, never an object per vertex.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace easel {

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
