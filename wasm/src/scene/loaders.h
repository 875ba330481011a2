// Model loaders: OBJ and PLY (ASCII, binary little and big endian), plain or gzip.
// This is one of the boundaries where input is checked (house rule 4): a malformed
// file yields a message naming the line or element and the reason, and `out` is
// left exactly as it was.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace easel {

struct LoadError {
  std::string message;  // e.g. "OBJ line 12: face index 40 is out of range (1..35)"
  // What a load that succeeded passed over, one a line, e.g. "OBJ line 9: normal
  // index 5 is out of range (...); its normals are computed from the faces instead".
  std::vector<std::string> warnings;
};

// Detects the format from the bytes (gzip magic, "ply" header, else OBJ).
bool load_model(const uint8_t* data, size_t size, Mesh& out, LoadError& error);

}  // namespace easel
