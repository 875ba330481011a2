// The world stage: places each object in the scene (A3). A world rotation turns
// the object about the scene's origin; its object-space rotation turned it about
// its own. The transform is rigid, so normals turn by the same rotation.
#include "pipeline/stages.h"
#include "pipeline/transform.h"
#include "scene/scene.h"

namespace easel {

void stage_world(Frame& f) {
  for (const ObjectRange& o : f.list->objects) {
    transform_points(f.position.data(), f.position.data(), o.firstVertex, o.vertexCount, o.world);
    const glm::mat3 rotation(o.world);
    if (!f.normal.empty())
      transform_directions(f.normal.data(), f.normal.data(), o.firstVertex, o.vertexCount, rotation);
    if (!f.tangent.empty())
      transform_directions(f.tangent.data(), f.tangent.data(), o.firstVertex, o.vertexCount, rotation);
  }
}

}  // namespace easel
