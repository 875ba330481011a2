// The object stage: each object's own scale, rotation and translation (A1, A2).
// It is also where the frame's vertex streams are filled from the triangle list.
#include <algorithm>

#include "pipeline/stages.h"
#include "pipeline/transform.h"
#include "scene/scene.h"

namespace easel {

void stage_object(Frame& f) {
  const TriangleList& list = *f.list;
  // Texture coordinates and model colours pass through unchanged (model colours are
  // the albedo that the view stage lights in place).
  if (!f.uv.empty()) std::copy(list.uvs.begin(), list.uvs.end(), f.uv.begin());
  if (list.hasColors() && !f.color.empty()) std::copy(list.colors.begin(), list.colors.end(), f.color.begin());

  for (const ObjectRange& o : list.objects) {
    transform_points(list.positions.data(), f.position.data(), o.firstVertex, o.vertexCount, o.object);
    if (!f.normal.empty())
      transform_directions(list.normals.data(), f.normal.data(), o.firstVertex, o.vertexCount, normal_matrix(o.object));
    if (!f.tangent.empty())
      transform_directions(list.tangents.data(), f.tangent.data(), o.firstVertex, o.vertexCount, glm::mat3(o.object));
  }
}

}  // namespace easel
