// The object stage: each object's own scale, rotation and translation (A1, A2).
#include "pipeline/stages.h"
#include "pipeline/transform.h"
#include "scene/scene.h"

namespace easel {

void stage_object(Frame& f) {
  for (const ObjectRange& o : f.list->objects)
    transform_object(f, list_vertices(f), o, o.object, normal_matrix(glm::mat3(o.object)), glm::mat3(o.object));
}

}  // namespace easel
