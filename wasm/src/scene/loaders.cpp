// Model loading: tells the format from the bytes, inflates gzip once, hands the
// text or binary to the OBJ or PLY reader, and finishes what both share. The
// mesh is built aside and moved into `out` only when everything has passed.
#include "scene/loaders.h"

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "core/inflate.h"
#include "scene/formats.h"

namespace easel {
namespace {

bool fail(LoadError& error, std::string message) {
  error.message = std::move(message);
  return false;
}

// "ply" alone on the first line, ended by "\n" or "\r\n".
bool is_ply(const uint8_t* data, size_t size) {
  return size >= 4 && std::memcmp(data, "ply", 3) == 0 &&
         (data[3] == '\n' || (size >= 5 && data[3] == '\r' && data[4] == '\n'));
}

// OBJ is text: a NUL byte near the start means a binary format not read here.
bool looks_binary(const uint8_t* data, size_t size) {
  return std::memchr(data, 0, size < 4096 ? size : 4096) != nullptr;
}

// Normals from a file are made unit length. A zero normal has no direction to
// keep; rather than invent one, the whole stream is dropped and the pipeline
// computes normals from the faces, as it does for files without any.
void normalize_normals(Mesh& mesh) {
  std::vector<float>& n = mesh.normals;
  for (size_t i = 0; i < n.size(); i += 3) {
    const double length = std::sqrt(double(n[i]) * n[i] + double(n[i + 1]) * n[i + 1] + double(n[i + 2]) * n[i + 2]);
    if (length == 0) {
      n.clear();
      return;
    }
    for (size_t k = i; k < i + 3; ++k) n[k] = float(n[k] / length);
  }
}

}  // namespace

bool load_model(const uint8_t* data, size_t size, Mesh& out, LoadError& error) {
  if (size == 0) return fail(error, "the file is empty");
  std::vector<uint8_t> inflated;
  if (is_gzip(data, size)) {
    std::string why;
    if (!gunzip(data, size, kMaxInflatedBytes, inflated, why)) return fail(error, why);
    if (inflated.empty()) return fail(error, "gzip: the file inflates to nothing (0 bytes)");
    if (is_gzip(inflated.data(), inflated.size()))
      return fail(error, "gzip: the inflated data is gzip again; only one level is read");
    data = inflated.data();
    size = inflated.size();
  }
  Mesh mesh;
  if (is_ply(data, size)) {
    if (!load_ply(data, size, mesh, error)) return false;
  } else if (looks_binary(data, size)) {
    return fail(error, "unknown format: the data is binary, but neither gzip nor PLY (and OBJ is text)");
  } else if (!load_obj(reinterpret_cast<const char*>(data), size, mesh, error)) {
    return false;
  }
  normalize_normals(mesh);
  if (long i = first_uv_out_of_range(mesh.uvs); i >= 0)
    return fail(error, "vertex " + std::to_string(i / 2) + ": texture coordinate " + std::to_string(mesh.uvs[i]) +
                           " is beyond +-1e6, where a float keeps no precision for texturing");
  out = std::move(mesh);
  return true;
}

}  // namespace easel
