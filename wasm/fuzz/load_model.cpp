// Fuzz target: easel_load_model, the entry through which the page loads a model
// file (OBJ; PLY in ASCII or binary of either byte order; each plain or gzip).
// Every input is loaded twice: by easel::load_model into a mesh that holds a
// known-good one, and through the C API into a scene that shows that same mesh.
//   - On success the mesh is whole: at least one triangle, every stream as long as
//     the vertex count says, every index in range, positions finite, normals unit,
//     colours in 0..1, texture coordinates within the limit; and the scene shows it.
//   - On failure there is a message, and the mesh and the scene are as they were.
// Both ways must agree. A gzip input is mutated inside as well as outside (see
// LLVMFuzzerCustomMutator), so the readers behind gunzip see varied content.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "api.h"
#include "core/inflate.h"
#include "core/mesh.h"
#include "fuzz.h"
#include "scene/loaders.h"
#include "scene/shapes.h"
#include "zlib_gzip.h"

namespace {

using easel::Mesh;

// What every load starts from, and what a failed one must leave: a shape with
// every stream but colours.
const Mesh& good_mesh() {
  static const Mesh mesh = [] {
    Mesh m;
    easel::make_shape("cube", 0, m);
    return m;
  }();
  return mesh;
}

std::string at(const char* stream, size_t i) { return std::string(stream) + "[" + std::to_string(i) + "]"; }

void require_length(const char* stream, const std::vector<float>& s, size_t per_vertex, size_t vertices) {
  FUZZ_REQUIRE(s.empty() || s.size() == per_vertex * vertices, std::string(stream) + " has " +
                                                                   std::to_string(s.size()) + " values for " +
                                                                   std::to_string(vertices) + " vertices");
}

void require_counts(const Mesh& m) {
  FUZZ_REQUIRE(m.positions.size() % 3 == 0 && !m.positions.empty(),
               "positions has " + std::to_string(m.positions.size()) + " values, not 3 per vertex");
  FUZZ_REQUIRE(m.indices.size() % 3 == 0 && !m.indices.empty(),
               "indices has " + std::to_string(m.indices.size()) + " values, not 3 per triangle");
  const size_t V = m.vertexCount();
  require_length("normals", m.normals, 3, V);
  require_length("colors", m.colors, 3, V);
  require_length("uvs", m.uvs, 2, V);
  for (size_t i = 0; i < m.indices.size(); ++i)
    FUZZ_REQUIRE(m.indices[i] < V,
                 at("indices", i) + " = " + std::to_string(m.indices[i]) + " with " + std::to_string(V) + " vertices");
}

// Normals are made unit length in double and stored as float: a few units in the
// last place off at most, far inside 1e-5.
void require_values(const Mesh& m) {
  for (size_t i = 0; i < m.positions.size(); ++i)
    FUZZ_REQUIRE(std::isfinite(m.positions[i]), at("positions", i) + " is not finite");
  for (size_t i = 0; i < m.normals.size(); i += 3) {
    const double x = m.normals[i], y = m.normals[i + 1], z = m.normals[i + 2];
    FUZZ_REQUIRE(std::fabs(std::sqrt(x * x + y * y + z * z) - 1) < 1e-5,
                 "normal of vertex " + std::to_string(i / 3) + " is not unit length");
  }
  for (size_t i = 0; i < m.colors.size(); ++i)
    FUZZ_REQUIRE(m.colors[i] >= 0 && m.colors[i] <= 1, at("colors", i) + " is outside 0..1");
  for (size_t i = 0; i < m.uvs.size(); ++i)
    FUZZ_REQUIRE(std::fabs(m.uvs[i]) <= easel::kMaxTextureCoordinate, at("uvs", i) + " is beyond the limit");
}

bool same_mesh(const Mesh& a, const Mesh& b) {
  return a.positions == b.positions && a.normals == b.normals && a.colors == b.colors && a.uvs == b.uvs &&
         a.indices == b.indices;
}

template <class T>
bool same_stream(const T* shown, const std::vector<T>& s) {
  if (s.empty()) return shown == nullptr;
  return shown && std::memcmp(shown, s.data(), s.size() * sizeof(T)) == 0;
}

// The C API's mesh, stream by stream, is `m`.
bool scene_shows(const Mesh& m) {
  return easel_mesh_vertex_count() == m.vertexCount() && easel_mesh_triangle_count() == m.triangleCount() &&
         same_stream(easel_mesh_positions(), m.positions) && same_stream(easel_mesh_normals(), m.normals) &&
         same_stream(easel_mesh_colors(), m.colors) && same_stream(easel_mesh_uvs(), m.uvs) &&
         same_stream(easel_mesh_indices(), m.indices);
}

void load_good_scene() {
  const Mesh& g = good_mesh();
  const int status = easel_load_mesh(g.positions.data(), uint32_t(g.vertexCount()), g.indices.data(),
                                     uint32_t(g.triangleCount()), g.normals.data(), nullptr, g.uvs.data());
  FUZZ_REQUIRE(status == 0, std::string("the known-good mesh does not load: ") + easel_last_error());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Mesh mesh = good_mesh();
  easel::LoadError error;
  const bool ok = easel::load_model(data, size, mesh, error);
  if (ok) {
    require_counts(mesh);
    require_values(mesh);
  } else {
    FUZZ_REQUIRE(!error.message.empty(), "the load failed with no message");
    FUZZ_REQUIRE(same_mesh(mesh, good_mesh()), "the failed load (" + error.message + ") changed the mesh it was given");
  }

  load_good_scene();
  const uint32_t version = easel_scene_version(EASEL_SCENE_PART_GEOMETRY);
  const int status = easel_load_model(data, uint32_t(size));
  FUZZ_REQUIRE((status == 0) == ok, "easel_load_model " + std::string(status == 0 ? "accepts" : "refuses") +
                                        " what load_model " + (ok ? "accepts" : "refuses"));
  if (ok) {
    FUZZ_REQUIRE(scene_shows(mesh), "the scene does not show the mesh that loaded");
  } else {
    FUZZ_REQUIRE(error.message == easel_last_error(), "easel_last_error() is not load_model's message");
    FUZZ_REQUIRE(easel_scene_version(EASEL_SCENE_PART_GEOMETRY) == version && scene_shows(good_mesh()),
                 "the failed load (" + error.message + ") changed the scene");
  }
  return 0;
}

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

// Half of the mutations of a gzip file change what it holds: inflated by zlib,
// mutated, compressed again. Mutating the compressed bytes alone would mostly meet
// the CRC check and never reach the OBJ and PLY readers behind it.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned seed) {
  std::minstd_rand random(seed);
  std::vector<uint8_t> inside;
  if (random() % 2 && easel::is_gzip(data, size) && fuzz::zlib_gunzip(data, size, 4 * max_size, inside)) {
    const size_t n = inside.size();
    inside.resize(2 * (n > max_size ? n : max_size));  // room for the mutation to grow it
    inside.resize(LLVMFuzzerMutate(inside.data(), n, inside.size()));
    const std::vector<uint8_t> gz = fuzz::zlib_gzip(inside.data(), inside.size());
    if (!gz.empty() && gz.size() <= max_size) {
      std::memcpy(data, gz.data(), gz.size());
      return gz.size();
    }
  }
  return LLVMFuzzerMutate(data, size, max_size);
}
