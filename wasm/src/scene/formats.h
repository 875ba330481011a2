// The model formats behind load_model (loaders.h). Each reads a whole file into a
// fresh Mesh, or fails with a message that names the place and the reason; the
// caller keeps the Mesh only on success.
#pragma once
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/mesh.h"
#include "scene/loaders.h"

namespace easel {

// Limits that refuse absurd counts before anything is allocated: 2^24 is 19 times
// the full Stanford dragon, and 2^24 vertices with every stream, plus as many
// triangles, take about 1 GiB: what the 2 GiB heap can hold next to the file.
constexpr uint64_t kMaxVertices = uint64_t(1) << 24;
constexpr uint64_t kMaxTriangles = uint64_t(1) << 24;

bool load_obj(const char* text, size_t size, Mesh& out, LoadError& error);
bool load_ply(const uint8_t* data, size_t size, Mesh& out, LoadError& error);

// A coordinate from a file, as the float the mesh stores. Text was parsed to the
// nearest double; rounding that to float can differ from rounding the decimal
// straight to float by one unit in the last place in rare halfway cases, and
// is what JavaScript's Math.fround(parseFloat(s)) gives, so tests can compare
// exactly. False for values past the float range.
inline bool to_float(double v, float& out) {
  if (!(std::fabs(v) <= double(FLT_MAX))) return false;
  out = float(v);
  return true;
}

}  // namespace easel
