// The object stage: each object's own scale, rotation and translation (A1, A2).
#include "pipeline/stages.h"
#include "pipeline/transform.h"
#include "scene/scene.h"

namespace easel {

void stage_object(Frame& f) {
  for (const ObjectRange& o : f.list->objects) {
    transform_points(f.position.data(), f.position.data(), o.firstVertex, o.vertexCount, o.object);
    if (!f.normal.empty())
      transform_directions(f.normal.data(), f.normal.data(), o.firstVertex, o.vertexCount,
                           normal_matrix(glm::mat3(o.object)));
    if (!f.tangent.empty())
      transform_directions(f.tangent.data(), f.tangent.data(), o.firstVertex, o.vertexCount, glm::mat3(o.object));
  }
}

}  // namespace easel
