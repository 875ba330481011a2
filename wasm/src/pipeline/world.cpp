// The world stage: places each object in the scene (A3). A world rotation turns
// the object about the scene's origin; its object-space rotation turned it about
// its own. The transform is rigid, so normals turn by the same rotation.
#include "pipeline/stages.h"
#include "pipeline/transform.h"
#include "scene/scene.h"

namespace easel {

void stage_world(Frame& f) {
  for (const ObjectRange& o : f.list->objects) {
    const glm::mat3 rotation(o.world);
    transform_object(f, frame_vertices(f), o, o.world, rotation, rotation);
  }
}

}  // namespace easel
