// Generated shapes, each with outward unit normals and texture coordinates.
#pragma once
#include <string>

#include "core/mesh.h"

namespace easel {

// Names: tetrahedron, cube, cylinder, cone, sphere, torus, teapot.
// tessellation is the number of segments per curved direction (for the teapot,
// the subdivisions per side of each Bezier patch); 0 picks the shape's default.
// Returns false for an unknown name and leaves `out` untouched.
bool make_shape(const std::string& name, int tessellation, Mesh& out);

Mesh make_teapot(int tessellation);  // 32 Newell patches; 6 gives 2,256 triangles

}  // namespace easel
