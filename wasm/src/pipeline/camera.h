// The frame's constants: the camera's view and projection matrices and the lights
// in view space, worked out once per frame before any stage runs, so a stage
// written by a student finds them ready whichever stages it replaces.
#pragma once
#include "pipeline/frame.h"

namespace easel {

glm::mat4 view_matrix(const Camera& c);                      // world -> view: the eye at the origin, looking down -z
glm::mat4 projection_matrix(const Camera& c, float aspect);  // view -> clip, OpenGL's conventions

struct Scene;

// The camera as frames draw it: near and far fitted to the scene's bounding sphere
// when the options leave them open.
Camera fitted_camera(const Scene& scene, const Options& options);

// Sets f.viewMatrix, f.projMatrix, and turns f.lights (world space) into view space.
void set_frame_constants(Frame& f);

}  // namespace easel
