// From the scene to triangles on screen, in double: the object, world, view and
// screen stages of the reference renderer.
#pragma once
#include "reference/frame.h"

namespace easel {

struct Scene;

namespace reference {

// The camera as the pipeline draws it: near and far fitted to the scene when the
// options leave them open, by the pipeline's own rule and in its float numbers,
// so that both draw with the very same planes.
Camera fitted_camera(const Scene& scene, const Options& options);

// Matrices, lights, material, and every list vertex in view and clip space;
// culling; per-face (flat) or per-vertex (Gouraud, textured) lighting.
void build_frame(const Scene& scene, const Options& options, Frame& f);

// Clips the visible triangles to near and far, divides, maps to the viewport and
// snaps: fills f.drawTris / f.drawIds and the screen fields of the vertices.
void clip_and_project(Frame& f);

}  // namespace reference
}  // namespace easel
