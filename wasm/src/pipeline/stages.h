// The reference variant of each stage. Each is one call over the whole frame
// (house rule 3), in the order of docs/design.md's table.
#pragma once
#include "pipeline/frame.h"

namespace easel {

void stage_object(Frame& f);  // list (object space) -> position/normal/tangent, object transforms
void stage_world(Frame& f);   // object -> world space, each object's world transform
void stage_view(Frame& f);    // world -> view space; culling, lighting, painter's sort
void stage_screen(Frame& f);  // projection, clipping, divide, viewport, snapping
// object, world and view at once, for a frame in which all three run the reference:
// one model-view transform per object, composed in double, from the list.
void stage_model_view(Frame& f);
// The raster stage's variants are in pipeline/raster/raster.h.

}  // namespace easel
