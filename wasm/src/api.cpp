// The exported C API: the one place where input from JavaScript is checked
// (house rule 4). Every function returns 0 on success or -1 with a message that
// easel_last_error() returns; code behind it trusts its arguments.
#include <cmath>
#include <cstring>
#include <string>

#include "scene/loaders.h"
#include "scene/scene.h"
#include "scene/shapes.h"
#include "scene/textures.h"

#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#define EXPORT extern "C" EMSCRIPTEN_KEEPALIVE
#else
#define EXPORT extern "C"
#endif

using namespace easel;

namespace {

Scene g_scene;
std::string g_error;

int fail(std::string message) {
  g_error = std::move(message);
  return -1;
}

template <class T>
const T* data_or_null(const std::vector<T>& v) {
  return v.empty() ? nullptr : v.data();
}

const Mesh& current_mesh() {
  static const Mesh empty;
  return g_scene.meshes.empty() ? empty : g_scene.meshes.front();
}

}  // namespace

EXPORT const char* easel_last_error() { return g_error.c_str(); }

// ---- Models ---------------------------------------------------------------

EXPORT int easel_load_shape(const char* name, int tessellation) {
  if (!name) return fail("load_shape: no name given");
  if (tessellation < 0 || tessellation > 256)
    return fail("load_shape: tessellation " + std::to_string(tessellation) + " is outside 0..256");
  Mesh mesh;
  if (!make_shape(name, tessellation, mesh)) return fail(std::string("unknown shape '") + name + "'");
  g_scene.setSingle(std::move(mesh));
  return 0;
}

EXPORT int easel_load_model(const uint8_t* bytes, uint32_t size) {
  if (!bytes && size) return fail("load_model: no data");
  Mesh mesh;
  LoadError error;
  if (!load_model(bytes, size, mesh, error)) return fail(error.message);
  g_scene.setSingle(std::move(mesh));
  return 0;
}

EXPORT uint32_t easel_mesh_vertex_count() { return uint32_t(current_mesh().vertexCount()); }
EXPORT uint32_t easel_mesh_triangle_count() { return uint32_t(current_mesh().triangleCount()); }
EXPORT const float* easel_mesh_positions() { return data_or_null(current_mesh().positions); }
EXPORT const float* easel_mesh_normals() { return data_or_null(current_mesh().normals); }
EXPORT const float* easel_mesh_colors() { return data_or_null(current_mesh().colors); }
EXPORT const float* easel_mesh_uvs() { return data_or_null(current_mesh().uvs); }
EXPORT const uint32_t* easel_mesh_indices() { return data_or_null(current_mesh().indices); }
