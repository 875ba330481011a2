// From the scene to triangles on screen, in double: the object, world, view and
// screen stages of the reference renderer.
#pragma once
#include "reference/frame.h"

namespace easel {

struct Scene;

namespace reference {

// Matrices, lights, material, and every list vertex in view and clip space;
// culling; per-face (flat) or per-vertex (Gouraud, textured) lighting.
void build_frame(const Scene& scene, const Options& options, Frame& f);

// Clips the visible triangles to near and far, divides, maps to the viewport and
// snaps: fills f.drawTris / f.drawIds and the screen fields of the vertices.
void clip_and_project(Frame& f);

}  // namespace reference
}  // namespace easel
