// The exported C API (declared in api.h): the one place where input from
// JavaScript is checked (house rule 4). Every function returns 0 on success or -1
// with a message that easel_last_error() returns; code behind it trusts its
// arguments.
#include "api.h"

#include <cmath>
#include <cstring>
#include <string>

#include "core/threads.h"
#include "pipeline/contract.h"
#include "pipeline/pipeline.h"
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

// The header's numbers are the pipeline's own enumerations, value for value.
static_assert(kStageCount == EASEL_STAGE_COUNT && int(Stage::Object) == EASEL_STAGE_OBJECT &&
              int(Stage::World) == EASEL_STAGE_WORLD && int(Stage::View) == EASEL_STAGE_VIEW &&
              int(Stage::Screen) == EASEL_STAGE_SCREEN && int(Stage::Raster) == EASEL_STAGE_RASTER);
static_assert(int(DepthMode::Standard) == EASEL_DEPTH_STANDARD && int(DepthMode::Reversed) == EASEL_DEPTH_REVERSED);
static_assert(int(Shading::Wireframe) == EASEL_SHADING_WIREFRAME && int(Shading::Flat) == EASEL_SHADING_FLAT &&
              int(Shading::Gouraud) == EASEL_SHADING_GOURAUD && int(Shading::Phong) == EASEL_SHADING_PHONG &&
              int(Shading::Textured) == EASEL_SHADING_TEXTURED && int(Shading::Bump) == EASEL_SHADING_BUMP &&
              EASEL_SHADING_COUNT == 6);
static_assert(int(RasterVariant::DDA) == EASEL_RASTER_DDA && int(RasterVariant::HalfSpace) == EASEL_RASTER_HALFSPACE &&
              EASEL_RASTER_COUNT == 2);
static_assert(int(Debug::None) == EASEL_DEBUG_NONE && int(Debug::Overdraw) == EASEL_DEBUG_OVERDRAW &&
              int(Debug::Depth) == EASEL_DEBUG_DEPTH && int(Debug::Normals) == EASEL_DEBUG_NORMALS &&
              int(Debug::Triangles) == EASEL_DEBUG_TRIANGLES && EASEL_DEBUG_COUNT == 5);
static_assert(int(Projection::Perspective) == EASEL_PROJECTION_PERSPECTIVE &&
              int(Projection::Orthographic) == EASEL_PROJECTION_ORTHOGRAPHIC);
static_assert(int(Filter::Nearest) == EASEL_FILTER_NEAREST && int(Filter::Bilinear) == EASEL_FILTER_BILINEAR);
static_assert(int(Wrap::Repeat) == EASEL_WRAP_REPEAT && int(Wrap::Clamp) == EASEL_WRAP_CLAMP);
static_assert(int(LightKind::Directional) == EASEL_LIGHT_KIND_DIRECTIONAL &&
              int(LightKind::Point) == EASEL_LIGHT_KIND_POINT);

namespace {

Pipeline g_pipeline;
Scene& g_scene = g_pipeline.scene;
std::string g_error;
std::string g_warnings;  // of the last load that succeeded
int g_lastStage = -2;    // -2: between frames; -1: frame begun, no stage run yet

// The scene the last frame was drawn from, for the pixel inspector, which reads the
// frame's streams and, through the frame, the scene's texture and height map: it
// tells the story only of a frame of the module's own stages whose scene is still
// the one it was drawn from.
struct Framed {
  bool own = false;  // a frame of the stages (not one the page's renderer drew)
  uint32_t geometry = 0, texture = 0;
};
Framed g_framed;

int fail(std::string message) {
  g_error = std::move(message);
  return -1;
}

bool in_frame() { return g_lastStage != -2; }

// Options may change only between frames: a frame's streams are sized for its options.
bool between_frames(const char* what) {
  if (!in_frame()) return true;
  fail(std::string(what) + ": cannot change options while a frame is being drawn");
  return false;
}

bool finite(const float* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string vec_text(const float* v) {
  return "(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + ")";
}

const char* kAxis[3] = {"x", "y", "z"};

// The first non-finite value of a stream, as "name[i] (vertex v, axis)", or "".
std::string first_non_finite(const char* name, const float* a, uint32_t vertices, int width) {
  for (uint64_t i = 0; i < uint64_t(vertices) * width; ++i) {
    if (std::isfinite(a[i])) continue;
    std::string axis = width == 3 ? std::string(", ") + kAxis[i % 3] : "";
    return std::string(name) + "[" + std::to_string(i) + "] is " + (std::isnan(a[i]) ? "NaN" : "infinite") +
           " (vertex " + std::to_string(i / width) + axis + ")";
  }
  return "";
}

const Mesh& current_mesh() {
  static const Mesh empty;
  return g_scene.meshes.empty() ? empty : g_scene.meshes.front();
}

}  // namespace

EXPORT const char* easel_last_error() { return g_error.c_str(); }

// ---- Models ---------------------------------------------------------------

EXPORT int easel_load_shape(const char* name, int tessellation) {
  if (!between_frames("load_shape")) return -1;
  if (!name) return fail("load_shape: no name given");
  if (tessellation < 0 || tessellation > 256)
    return fail("load_shape: tessellation " + std::to_string(tessellation) + " is outside 0..256");
  Mesh mesh;
  if (!make_shape(name, tessellation, mesh)) return fail(std::string("unknown shape '") + name + "'");
  g_scene.setSingle(std::move(mesh));
  g_warnings.clear();
  return 0;
}

EXPORT int easel_load_model(const uint8_t* bytes, uint32_t size) {
  if (!between_frames("load_model")) return -1;
  if (!bytes && size) return fail("load_model: no data");
  Mesh mesh;
  LoadError error;
  if (!load_model(bytes, size, mesh, error)) return fail(error.message);
  g_scene.setSingle(std::move(mesh));
  g_warnings.clear();
  for (const std::string& w : error.warnings) g_warnings += (g_warnings.empty() ? "" : "\n") + w;
  return 0;
}

EXPORT const char* easel_last_warnings() { return g_warnings.c_str(); }

EXPORT uint32_t easel_mesh_vertex_count() { return uint32_t(current_mesh().vertexCount()); }
EXPORT uint32_t easel_mesh_triangle_count() { return uint32_t(current_mesh().triangleCount()); }
EXPORT const float* easel_mesh_positions() { return data_or_null(current_mesh().positions); }
EXPORT const float* easel_mesh_normals() { return data_or_null(current_mesh().normals); }
EXPORT const float* easel_mesh_colors() { return data_or_null(current_mesh().colors); }
EXPORT const float* easel_mesh_uvs() { return data_or_null(current_mesh().uvs); }
EXPORT const uint32_t* easel_mesh_indices() { return data_or_null(current_mesh().indices); }

// A mesh handed over from JavaScript: every value is checked here, once.
EXPORT int easel_load_mesh(const float* positions, uint32_t vertices, const uint32_t* indices, uint32_t triangles,
                           const float* normals, const float* colors, const float* uvs) {
  if (!between_frames("loadMesh")) return -1;
  constexpr uint32_t kMax = 1u << 26;
  if (vertices == 0 || !positions) return fail("loadMesh: positions is empty");
  if (triangles == 0 || !indices) return fail("loadMesh: indices is empty");
  if (vertices > kMax || triangles > kMax)
    return fail("loadMesh: " + std::to_string(vertices) + " vertices and " + std::to_string(triangles) +
                " triangles is more than the limit of " + std::to_string(kMax));
  struct Named {
    const char* name;
    const float* data;
    int width;
  };
  for (Named s : {Named{"positions", positions, 3}, Named{"normals", normals, 3}, Named{"colors", colors, 3},
                  Named{"uvs", uvs, 2}}) {
    if (!s.data) continue;
    std::string bad = first_non_finite(s.name, s.data, vertices, s.width);
    if (!bad.empty()) return fail("loadMesh: " + bad);
  }
  for (uint64_t i = 0; i < uint64_t(triangles) * 3; ++i)
    if (indices[i] >= vertices)
      return fail("loadMesh: indices[" + std::to_string(i) + "] = " + std::to_string(indices[i]) +
                  " is past the last vertex (the mesh has " + std::to_string(vertices) + " vertices)");
  if (colors)
    for (uint64_t i = 0; i < uint64_t(vertices) * 3; ++i)
      if (colors[i] < 0 || colors[i] > 1)
        return fail("loadMesh: colors[" + std::to_string(i) + "] = " + std::to_string(colors[i]) + " is outside 0..1");
  Mesh mesh;
  if (uvs) mesh.uvs.assign(uvs, uvs + size_t(vertices) * 2);
  if (long i = first_uv_out_of_range(mesh.uvs); i >= 0)
    return fail("loadMesh: uvs[" + std::to_string(i) + "] = " + std::to_string(uvs[i]) +
                " is beyond +-1e6, where a float keeps no precision for texturing");
  mesh.positions.assign(positions, positions + size_t(vertices) * 3);
  mesh.indices.assign(indices, indices + size_t(triangles) * 3);
  if (normals) mesh.normals.assign(normals, normals + size_t(vertices) * 3);
  if (colors) mesh.colors.assign(colors, colors + size_t(vertices) * 3);
  g_scene.setSingle(std::move(mesh));
  g_warnings.clear();
  return 0;
}

// ---- Scene objects --------------------------------------------------------

EXPORT uint32_t easel_object_count() { return uint32_t(g_scene.objects.size()); }

// Adds another object showing the first object's mesh; returns its number or -1.
EXPORT int easel_add_object() {
  if (!between_frames("add_object")) return -1;
  if (g_scene.objects.empty()) return fail("add_object: the scene has no mesh yet");
  g_scene.objects.push_back(SceneObject{g_scene.objects[0].mesh, {}, {}});
  g_scene.touch();
  return int(g_scene.objects.size() - 1);
}

EXPORT int easel_set_object_transform(uint32_t object, const float* scale, const float* rotate,
                                      const float* translate) {
  if (!between_frames("set_object_transform")) return -1;
  if (object >= g_scene.objects.size()) return fail("set_object_transform: no object " + std::to_string(object));
  if (!scale || !rotate || !translate || !finite(scale, 3) || !finite(rotate, 3) || !finite(translate, 3))
    return fail("set_object_transform: scale, rotate and translate must be three finite numbers each");
  ObjectTransform& t = g_scene.objects[object].object;
  t.scale = glm::vec3(scale[0], scale[1], scale[2]);
  t.rotate = glm::vec3(rotate[0], rotate[1], rotate[2]);
  t.translate = glm::vec3(translate[0], translate[1], translate[2]);
  return 0;
}

EXPORT int easel_set_world_transform(uint32_t object, const float* rotate, const float* translate) {
  if (!between_frames("set_world_transform")) return -1;
  if (object >= g_scene.objects.size()) return fail("set_world_transform: no object " + std::to_string(object));
  if (!rotate || !translate || !finite(rotate, 3) || !finite(translate, 3))
    return fail("set_world_transform: rotate and translate must be three finite numbers each");
  WorldTransform& t = g_scene.objects[object].world;
  t.rotate = glm::vec3(rotate[0], rotate[1], rotate[2]);
  t.translate = glm::vec3(translate[0], translate[1], translate[2]);
  return 0;
}

// Bounds of the scene in world space: min x y z, max x y z.
EXPORT void easel_scene_bounds(float* out) {
  Bounds b = g_scene.worldBounds();
  for (int i = 0; i < 3; ++i) {
    out[i] = b.min[i];
    out[3 + i] = b.max[i];
  }
}

// ---- Options --------------------------------------------------------------

EXPORT int easel_set_size(int width, int height) {
  if (!between_frames("set_size")) return -1;
  if (width < 1 || height < 1 || width > 4096 || height > 4096)
    return fail("size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1..4096 on a side");
  g_pipeline.options.width = width;
  g_pipeline.options.height = height;
  return 0;
}

namespace {
template <class Enum>
int set_enum(const char* what, int value, int count, Enum& field) {
  if (!between_frames(what)) return -1;
  if (value < 0 || value >= count)
    return fail(std::string(what) + ": " + std::to_string(value) + " is not one of 0.." + std::to_string(count - 1));
  field = Enum(value);
  return 0;
}
}  // namespace

EXPORT int easel_set_shading(int s) {
  return set_enum("set_shading", s, EASEL_SHADING_COUNT, g_pipeline.options.shading);
}
EXPORT int easel_set_raster(int r) { return set_enum("set_raster", r, EASEL_RASTER_COUNT, g_pipeline.options.raster); }
EXPORT int easel_set_debug(int d) { return set_enum("set_debug", d, EASEL_DEBUG_COUNT, g_pipeline.options.debug); }
EXPORT int easel_set_zbuffer(int on) { return set_enum("set_zbuffer", on, 2, g_pipeline.options.zbuffer); }
EXPORT int easel_set_depth(int mode) {
  return set_enum("set_depth", mode, EASEL_DEPTH_COUNT, g_pipeline.options.depth);
}
EXPORT int easel_set_cull(int on) { return set_enum("set_cull", on, 2, g_pipeline.options.cull); }

EXPORT int easel_available_threads() { return available_threads(); }
EXPORT int easel_set_threads(int threads) {
  if (!between_frames("set_threads")) return -1;
  const int most = available_threads();
  if (threads < 1 || threads > most)
    return fail("threads: " + std::to_string(threads) + " is outside 1.." + std::to_string(most) +
                (most == 1 ? " (this module has no threads: the page is not cross-origin isolated)"
                           : " (the threads this module started with)"));
  g_pipeline.options.threads = threads;
  return 0;
}

EXPORT int easel_set_background(uint32_t rgba) {
  if (!between_frames("set_background")) return -1;
  g_pipeline.options.background = rgba;
  return 0;
}

// near = far = 0 fits them to the scene; orthoHeight 0 takes what fovY sees at the target.
EXPORT int easel_set_camera(const float* eye, const float* target, const float* up, float fovY, float orthoHeight,
                            float near, float far, int projection) {
  if (!between_frames("set_camera")) return -1;
  if (!eye || !target || !up || !finite(eye, 3) || !finite(target, 3) || !finite(up, 3))
    return fail("camera: eye, target and up must be three finite numbers each");
  glm::vec3 e(eye[0], eye[1], eye[2]), t(target[0], target[1], target[2]), u(up[0], up[1], up[2]);
  glm::vec3 d = t - e;
  if (!(glm::length(d) > 0)) return fail("camera: eye and target are the same point " + vec_text(eye));
  if (!(glm::length(glm::cross(d, u)) > 1e-6f * glm::length(d) * glm::length(u)))
    return fail("camera: up " + vec_text(up) + " is zero or parallel to the view direction");
  if (!(fovY > 0 && fovY < 180)) return fail("camera: fovY " + std::to_string(fovY) + " is outside (0, 180) degrees");
  if (!(orthoHeight >= 0 && std::isfinite(orthoHeight))) return fail("camera: orthoHeight must be 0 or positive");
  bool fit = near == 0 && far == 0;
  if (!fit && !(near > 0 && far > near && std::isfinite(far)))
    return fail("camera: near " + std::to_string(near) + " and far " + std::to_string(far) +
                " must satisfy 0 < near < far (or both be 0 to fit the scene)");
  if (projection < 0 || projection >= EASEL_PROJECTION_COUNT)
    return fail("camera: projection must be 0 (perspective) or 1 (orthographic)");
  Camera& c = g_pipeline.options.camera;
  for (int i = 0; i < 3; ++i) {
    c.eye[i] = eye[i];
    c.target[i] = target[i];
    c.up[i] = up[i];
  }
  c.fovY = fovY;
  c.orthoHeight = orthoHeight;
  c.near = near;
  c.far = far;
  c.projection = Projection(projection);
  return 0;
}

// ---- Lighting --------------------------------------------------------------

EXPORT int easel_set_material(const float* albedo, float ambient, float diffuse, float specular, float shininess) {
  if (!between_frames("set_material")) return -1;
  if (!albedo || !finite(albedo, 3) || albedo[0] < 0 || albedo[1] < 0 || albedo[2] < 0 || albedo[0] > 1 ||
      albedo[1] > 1 || albedo[2] > 1)
    return fail("material: albedo must be three numbers from 0 to 1");
  for (float k : {ambient, diffuse, specular})
    if (!(k >= 0 && k <= 1)) return fail("material: ambient, diffuse and specular must each be from 0 to 1");
  if (!(shininess >= 1 && shininess <= 4096)) return fail("material: shininess must be from 1 to 4096");
  g_scene.material = Material{glm::vec3(albedo[0], albedo[1], albedo[2]), ambient, diffuse, specular, shininess};
  return 0;
}

// Lights in world space, 7 floats each: kind (0 directional, 1 point), then the
// direction towards the light or the position, then the colour.
EXPORT int easel_set_lights(const float* data, int count) {
  if (!between_frames("set_lights")) return -1;
  if (count < 0 || count > kMaxLights) return fail("lights: from 0 to " + std::to_string(kMaxLights) + " lights");
  if (count > 0 && !data) return fail("lights: no data for " + std::to_string(count) + " lights");
  Lights lights;
  for (int i = 0; i < count; ++i) {
    const float* l = data + 7 * i;
    const std::string which = "lights[" + std::to_string(i) + "]";
    if (!finite(l, 7)) return fail(which + ": every value must be a finite number");
    if (l[0] != EASEL_LIGHT_KIND_DIRECTIONAL && l[0] != EASEL_LIGHT_KIND_POINT)
      return fail(which + ": kind must be directional or point");
    glm::vec3 v(l[1], l[2], l[3]), color(l[4], l[5], l[6]);
    if (l[0] == 0 && !(glm::length(v) > 0)) return fail(which + ": a directional light needs a nonzero direction");
    if (color.x < 0 || color.y < 0 || color.z < 0) return fail(which + ": colour must not be negative");
    lights.light[i] = Light{LightKind(int(l[0])), l[0] == 0 ? glm::normalize(v) : v, color};
  }
  lights.count = count;
  g_scene.lights = lights;
  return 0;
}

// ---- Textures from JavaScript ---------------------------------------------

EXPORT int easel_set_texture_rgba(const uint8_t* rgba, int width, int height) {
  if (!between_frames("set_texture")) return -1;
  if (!rgba || width < 1 || height < 1 || width > 8192 || height > 8192)
    return fail("set_texture: " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1..8192 on a side");
  Texture& t = g_scene.texture;
  t.width = width;
  t.height = height;
  t.texels.resize(size_t(width) * height);
  std::memcpy(t.texels.data(), rgba, t.texels.size() * 4);
  g_scene.heightMap = height_from_luminance(t);
  ++g_scene.textureVersion;
  return 0;
}

EXPORT int easel_set_sampler(int filter, int wrap) {
  if (!between_frames("set_sampler")) return -1;
  if (filter < 0 || filter >= EASEL_FILTER_COUNT || wrap < 0 || wrap >= EASEL_WRAP_COUNT)
    return fail("set_sampler: filter must be 0 (nearest) or 1 (bilinear), wrap 0 (repeat) or 1 (clamp)");
  g_scene.texture.filter = Filter(filter);
  g_scene.texture.wrap = Wrap(wrap);
  return 0;
}

// ---- Frames ---------------------------------------------------------------
// A frame is begin, the stages in order (the page may skip one and run its own
// code in its place), end.

EXPORT int easel_frame_begin(int target) {
  if (in_frame()) return fail("frame_begin: the previous frame has not ended");
  if (target < 0 || target > 1) return fail("frame_begin: target must be 0 or 1");
  g_pipeline.beginFrame(target);
  g_framed = {true, g_scene.version, g_scene.textureVersion};
  g_lastStage = -1;
  return 0;
}

EXPORT int easel_run_stage(int stage) {
  if (!in_frame()) return fail("run_stage: no frame begun");
  if (stage < 0 || stage >= kStageCount) return fail("run_stage: no stage " + std::to_string(stage));
  if (stage <= g_lastStage) return fail("run_stage: stage " + std::to_string(stage) + " has already run this frame");
  g_pipeline.runStage(Stage(stage));
  g_lastStage = stage;
  return 0;
}

EXPORT int easel_run_model_view() {
  if (!in_frame()) return fail("run_model_view: no frame begun");
  if (g_lastStage != -1) return fail("run_model_view: a stage has already run this frame");
  g_pipeline.runModelView();
  g_lastStage = int(Stage::View);
  return 0;
}

EXPORT int easel_frame_end() {
  if (!in_frame()) return fail("frame_end: no frame begun");
  g_pipeline.endFrame();
  g_lastStage = -2;
  return 0;
}

// A frame the page draws whole with its own renderer (the WebGL2 baseline): the
// frame's matrices, lights, material and camera are set for it to read, and colour
// buffer `target` is sized for its picture; no stage may run in it.
EXPORT int easel_frame_begin_outside(int target) {
  if (in_frame()) return fail("frame_begin_outside: the previous frame has not ended");
  if (target < 0 || target > 1) return fail("frame_begin_outside: target must be 0 or 1");
  g_pipeline.beginOutsideFrame(target);
  g_framed.own = false;
  g_lastStage = kStageCount - 1;
  return 0;
}

EXPORT int easel_render(int target) {
  if (easel_frame_begin(target)) return -1;
  g_pipeline.runModelView();
  for (int s = int(Stage::Screen); s < kStageCount; ++s) g_pipeline.runStage(Stage(s));
  g_lastStage = kStageCount - 1;
  return easel_frame_end();
}

EXPORT uint32_t* easel_color_buffer(int target) {
  return target == 1 ? g_pipeline.colorBuffer(1) : g_pipeline.colorBuffer(0);
}
EXPORT uint32_t* easel_frame_color() { return g_pipeline.frame().target.color; }
EXPORT const float* easel_depth_buffer() { return g_pipeline.frame().target.depth; }
EXPORT const uint16_t* easel_overdraw_buffer() { return g_pipeline.frame().target.overdraw; }
EXPORT int easel_width() { return g_pipeline.options.width; }
EXPORT int easel_height() { return g_pipeline.options.height; }

EXPORT uint32_t easel_stat_triangles_in() { return g_pipeline.stats().trianglesIn; }
EXPORT uint32_t easel_stat_triangles_drawn() { return g_pipeline.stats().trianglesDrawn; }
EXPORT double easel_stat_pixels_written() { return g_pipeline.stats().pixelsWritten; }
EXPORT uint32_t easel_stat_allocations() { return g_pipeline.stats().allocations; }
EXPORT uint32_t easel_stat_streams() { return g_pipeline.stats().streams; }
EXPORT double easel_stat_stream_bytes() { return g_pipeline.stats().streamBytes; }
EXPORT int easel_stat_threads() { return g_pipeline.stats().threads; }
EXPORT double easel_frame_clear_ms() { return g_pipeline.clearMs(); }
EXPORT double easel_heap_bytes() {
#ifdef __EMSCRIPTEN__
  return double(__builtin_wasm_memory_size(0)) * 65536.0;
#else
  return 0;
#endif
}

// ---- The frame's streams, for stages written in JavaScript ---------------
// Each stream by number: its first element, its length in elements, and (for
// those a stage writes) a resize that keeps the capacity from frame to frame.
// The numbers are api.h's easel_stream.

namespace {

struct StreamRef {
  void* data;
  size_t size;
  bool writable;
};

template <class T>
StreamRef ref(const Stream<T>& s, bool writable) {
  return {s.empty() ? nullptr : (void*)s.data(), s.size(), writable};
}

StreamRef frame_stream(int id) {
  Frame& f = g_pipeline.frame();
  switch (id) {
    case EASEL_STREAM_POSITION: return ref(f.position, true);
    case EASEL_STREAM_NORMAL: return ref(f.normal, true);
    case EASEL_STREAM_COLOR: return ref(f.color, true);
    case EASEL_STREAM_UV: return ref(f.uv, true);
    case EASEL_STREAM_TANGENT: return ref(f.tangent, true);
    case EASEL_STREAM_FACE_COLOR: return ref(f.faceColor, true);
    case EASEL_STREAM_VISIBLE: return ref(f.visible, true);
    case EASEL_STREAM_SCREEN_XY: return ref(f.screenXY, true);
    case EASEL_STREAM_SCREEN_Z: return ref(f.screenZ, true);
    case EASEL_STREAM_SCREEN_INV_W: return ref(f.screenInvW, true);
    case EASEL_STREAM_DRAW_TRIS: return ref(f.drawTris, true);
    case EASEL_STREAM_DRAW_IDS: return ref(f.drawIds, true);
    case EASEL_STREAM_LIST_POSITION: return ref(f.list->positions, false);
    case EASEL_STREAM_LIST_NORMAL: return ref(f.list->normals, false);
    case EASEL_STREAM_LIST_COLOR: return ref(f.list->colors, false);
    case EASEL_STREAM_LIST_UV: return ref(f.list->uvs, false);
    default: return ref(f.list->indices, false);
  }
}

template <class T>
void* resize(Stream<T>& s, uint32_t n) {
  s.resize(n);
  return s.empty() ? nullptr : s.data();
}

}  // namespace

EXPORT void* easel_frame_stream(int id) {
  return id >= 0 && id < EASEL_STREAM_COUNT && in_frame() ? frame_stream(id).data : nullptr;
}
EXPORT uint32_t easel_frame_stream_length(int id) {
  return id >= 0 && id < EASEL_STREAM_COUNT && in_frame() ? uint32_t(frame_stream(id).size) : 0;
}

// Resizes a stream the stages write to n elements; returns its first element, or
// null with a message. Growing keeps what was there.
EXPORT void* easel_frame_stream_resize(int id, uint32_t n) {
  if (!in_frame()) return fail("resize: streams can be resized only during a frame"), nullptr;
  if (id < 0 || id >= EASEL_STREAM_COUNT) return fail("resize: no stream " + std::to_string(id)), nullptr;
  if (!frame_stream(id).writable) return fail("resize: the triangle list is read only"), nullptr;
  if (n > (1u << 27)) return fail("resize: " + std::to_string(n) + " elements is more than the limit of 2^27"), nullptr;
  Frame& f = g_pipeline.frame();
  switch (id) {
    case EASEL_STREAM_POSITION: return resize(f.position, n);
    case EASEL_STREAM_NORMAL: return resize(f.normal, n);
    case EASEL_STREAM_COLOR: return resize(f.color, n);
    case EASEL_STREAM_UV: return resize(f.uv, n);
    case EASEL_STREAM_TANGENT: return resize(f.tangent, n);
    case EASEL_STREAM_FACE_COLOR: return resize(f.faceColor, n);
    case EASEL_STREAM_VISIBLE: return resize(f.visible, n);
    case EASEL_STREAM_SCREEN_XY: return resize(f.screenXY, n);
    case EASEL_STREAM_SCREEN_Z: return resize(f.screenZ, n);
    case EASEL_STREAM_SCREEN_INV_W: return resize(f.screenInvW, n);
    case EASEL_STREAM_DRAW_TRIS: return resize(f.drawTris, n);
    default: return resize(f.drawIds, n);
  }
}

// The frame's matrices, 16 floats each, column-major: 0 view, 1 projection, and
// for object i, 2 + 2i its object transform and 3 + 2i its world transform.
EXPORT const float* easel_frame_matrix(uint32_t which) {
  Frame& f = g_pipeline.frame();
  if (which == 0) return &f.viewMatrix[0][0];
  if (which == 1) return &f.projMatrix[0][0];
  const uint32_t object = (which - 2) / 2;
  if (!in_frame() || object >= f.list->objects.size()) return nullptr;
  const ObjectRange& o = f.list->objects[object];
  return which % 2 == 0 ? &o.object[0][0] : &o.world[0][0];
}

EXPORT uint32_t easel_frame_object_count() {
  return in_frame() ? uint32_t(g_pipeline.frame().list->objects.size()) : 0;
}
EXPORT uint32_t easel_frame_object_first_vertex(uint32_t i) {
  return i < easel_frame_object_count() ? g_pipeline.frame().list->objects[i].firstVertex : 0;
}
EXPORT uint32_t easel_frame_object_vertex_count(uint32_t i) {
  return i < easel_frame_object_count() ? g_pipeline.frame().list->objects[i].vertexCount : 0;
}

// Object i's transforms as the scene gives them, for a stage that builds the
// matrices itself: object scale, rotation (degrees about x, y, z) and translation,
// then world rotation and translation; 15 floats.
EXPORT int easel_frame_object_transform(uint32_t i, float* out) {
  if (i >= g_scene.objects.size() || !out) return fail("frame_object_transform: no object " + std::to_string(i));
  const SceneObject& o = g_scene.objects[i];
  const glm::vec3 parts[5] = {o.object.scale, o.object.rotate, o.object.translate, o.world.rotate, o.world.translate};
  for (int k = 0; k < 5; ++k) std::memcpy(out + 3 * k, &parts[k], sizeof parts[k]);
  return 0;
}

// Light i of the frame, in view space: kind (0 directional, 1 point), the
// direction towards it or its position, its colour. Returns the light count.
EXPORT int easel_frame_light(int i, float* out) {
  const Lights& l = g_pipeline.frame().lights;
  if (i >= 0 && i < l.count && out) {
    out[0] = float(int(l.light[i].kind));
    for (int k = 0; k < 3; ++k) {
      out[1 + k] = l.light[i].vector[k];
      out[4 + k] = l.light[i].color[k];
    }
  }
  return l.count;
}

// The frame's texture (null when the scene has none): its texels, RGBA8 row by row
// from v = 0, and its height map, one height in [0, 1] per texel, for bump mapping.
EXPORT const uint32_t* easel_frame_texels() {
  const Texture* t = g_pipeline.frame().texture;
  return t ? t->texels.data() : nullptr;
}
EXPORT const float* easel_frame_height_map() {
  return g_pipeline.frame().texture ? g_pipeline.frame().heightMap : nullptr;
}

// The material: albedo r g b, ambient, diffuse, specular, shininess.
EXPORT void easel_frame_material(float* out) {
  const Material& m = g_pipeline.frame().material;
  const float v[8] = {m.albedo.x, m.albedo.y, m.albedo.z, m.ambient, m.diffuse, m.specular, m.shininess, 0};
  std::memcpy(out, v, sizeof v);
}

// The camera the frame uses, near and far fitted: eye, target, up, fovY, near,
// far, projection (0 perspective, 1 orthographic).
EXPORT void easel_frame_camera(float* out) {
  if (!g_pipeline.frame().options) return;
  const Camera& c = g_pipeline.frame().options->camera;
  for (int k = 0; k < 3; ++k) {
    out[k] = c.eye[k];
    out[3 + k] = c.target[k];
    out[6 + k] = c.up[k];
  }
  out[9] = c.fovY;
  out[10] = c.near;
  out[11] = c.far;
  out[12] = float(int(c.projection));
}

// The contract check after a stage the page ran in place of the reference one.
EXPORT int easel_check_stage(int stage) {
  if (!in_frame()) return fail("check_stage: no frame begun");
  if (stage < 0 || stage >= kStageCount) return fail("check_stage: no stage " + std::to_string(stage));
  std::string message;
  return check_after_stage(g_pipeline.frame(), Stage(stage), message) ? 0 : fail(message);
}

// The screen stage's output, for a raster stage written in JavaScript.
EXPORT uint32_t easel_screen_vertex_count() { return uint32_t(g_pipeline.frame().screenZ.size()); }
EXPORT uint32_t easel_draw_count() { return uint32_t(g_pipeline.frame().drawIds.size()); }
EXPORT const uint32_t* easel_draw_tris() { return data_or_null(g_pipeline.frame().drawTris); }
EXPORT const uint32_t* easel_draw_ids() { return data_or_null(g_pipeline.frame().drawIds); }
EXPORT const int32_t* easel_screen_xy() { return data_or_null(g_pipeline.frame().screenXY); }
EXPORT const float* easel_face_colors() { return data_or_null(g_pipeline.frame().faceColor); }
EXPORT const float* easel_vertex_colors() { return data_or_null(g_pipeline.frame().color); }

// ---- Textures ----
// The procedural textures (checker, bricks, noise), size x size texels. The sampler
// settings of the current texture are kept.

EXPORT int easel_make_texture(const char* name, int size) {
  if (!between_frames("make_texture")) return -1;
  if (!name) return fail("make_texture: no name given");
  if (size < 1 || size > 4096) return fail("make_texture: size " + std::to_string(size) + " is outside 1..4096");
  if (!make_texture(name, size, g_scene.texture)) return fail(std::string("unknown texture '") + name + "'");
  g_scene.heightMap = height_from_luminance(g_scene.texture);
  ++g_scene.textureVersion;
  return 0;
}

EXPORT const uint32_t* easel_texture_texels() { return data_or_null(g_scene.texture.texels); }
EXPORT int easel_texture_width() { return g_scene.texture.width; }
EXPORT int easel_texture_height() { return g_scene.texture.height; }
// The sampler: filter (0 nearest, 1 bilinear) + 2 * wrap (0 repeat, 1 clamp).
EXPORT int easel_texture_sampler() { return int(g_scene.texture.filter) + 2 * int(g_scene.texture.wrap); }
// What a renderer that keeps its own copy of the scene watches: 0 the triangle
// list's version, 1 the texture's.
EXPORT uint32_t easel_scene_version(int which) {
  return which == EASEL_SCENE_PART_GEOMETRY ? g_scene.version : g_scene.textureVersion;
}

// ---- Loaders --------------------------------------------------------------
// gzip on its own, for tools and tests of the decoder that load_model uses.

#include "core/inflate.h"

namespace {
std::vector<uint8_t> g_gunzipped;
}

// Inflates a gzip file into a buffer the module keeps (until the next call) and
// returns its length, or -1. max_bytes caps the output; 0 means the loaders' cap.
EXPORT int32_t easel_gunzip(const uint8_t* bytes, uint32_t size, uint32_t max_bytes) {
  g_gunzipped = std::vector<uint8_t>();
  if (!bytes && size) return fail("gunzip: no data");
  if (max_bytes > kMaxInflatedBytes)
    return fail("gunzip: max_bytes " + std::to_string(max_bytes) + " is above the limit of " +
                std::to_string(kMaxInflatedBytes));
  if (!is_gzip(bytes, size)) return fail("gunzip: not gzip data (it does not start with 1f 8b)");
  std::string error;
  if (!gunzip(bytes, size, max_bytes ? max_bytes : kMaxInflatedBytes, g_gunzipped, error)) {
    g_gunzipped = std::vector<uint8_t>();
    return fail(error);
  }
  return int32_t(g_gunzipped.size());
}

EXPORT const uint8_t* easel_gunzip_result() { return data_or_null(g_gunzipped); }

// ---- Reference renderer and error ----
// The exact reference picture of the current scene and options, in its own
// buffers (wasm/src/reference/), and the error of a frame against it.

#include "reference/error.h"
#include "reference/reference.h"

namespace {
reference::Picture g_reference;
std::vector<double> g_referenceXY;
}  // namespace

EXPORT int easel_reference_render() {
  if (!between_frames("reference_render")) return -1;
  std::string error;
  return reference::render(g_scene, g_pipeline.options, g_reference, error) ? 0 : fail(error);
}

EXPORT const uint32_t* easel_reference_color() { return data_or_null(g_reference.color); }
EXPORT const double* easel_reference_depth() { return data_or_null(g_reference.depth); }
EXPORT const uint16_t* easel_reference_coverage() { return data_or_null(g_reference.coverage); }
EXPORT const uint32_t* easel_reference_ids() { return data_or_null(g_reference.ids); }
EXPORT int easel_reference_width() { return g_reference.width; }
EXPORT int easel_reference_height() { return g_reference.height; }

// The reference's snapped screen position of each vertex of the scene's triangle
// list, x y in pixels (y down), NaN for a vertex that no drawn triangle uses.
EXPORT uint32_t easel_reference_vertex_count() { return g_reference.frame.listVertices; }
EXPORT const double* easel_reference_screen_xy() {
  const reference::Frame& f = g_reference.frame;
  g_referenceXY.assign(2 * size_t(f.listVertices), NAN);
  for (uint32_t v : f.drawTris)
    if (v < f.listVertices)
      g_referenceXY[2 * v] = double(f.vertices[v].x) / 256, g_referenceXY[2 * v + 1] = double(f.vertices[v].y) / 256;
  return data_or_null(g_referenceXY);
}

// What the reference computed at pixel (x, y), 10 doubles: the winning triangle,
// its window depth, barycentrics b0 b1 b2, perspective weights l0 l1 l2, u and v.
// Returns 0, or -1 where no triangle covers the pixel.
EXPORT int easel_reference_probe(int x, int y, double* out) {
  if (!out) return fail("reference_probe: no output given");
  reference::Sample s;
  const bool hit = reference::probe(g_reference, x, y, s);
  const double v[10] = {hit ? double(s.id) : -1, s.z, s.b.x, s.b.y, s.b.z, s.l.x, s.l.y, s.l.z, s.uv.x, s.uv.y};
  std::memcpy(out, v, sizeof v);
  return hit ? 0 : -1;
}

namespace {
// 8 doubles: coverage share, max and mean colour difference, PSNR, depth-order
// mistakes, pixels won by another triangle, pixels of differing coverage, pixels.
int error_out(const uint32_t* picture, const uint32_t* ids, double* out) {
  reference::ErrorFigures e;
  reference::picture_error(g_reference, picture, ids, g_pipeline.options.background, e);
  const double v[8] = {e.coverage,   e.maxDiff,       e.meanDiff,        e.psnr,
                       e.depthOrder, e.winnerDiffers, e.coverageDiffers, e.pixels};
  std::memcpy(out, v, sizeof v);
  return 0;
}

bool reference_fits(const char* what) {
  if (g_reference.color.empty())
    return fail(std::string(what) + ": no reference picture yet (easel_reference_render)"), false;
  if (g_reference.width != g_pipeline.options.width || g_reference.height != g_pipeline.options.height)
    return fail(std::string(what) + ": the reference is " + std::to_string(g_reference.width) + "x" +
                std::to_string(g_reference.height) + ", the frame " + std::to_string(g_pipeline.options.width) + "x" +
                std::to_string(g_pipeline.options.height) + ": render the reference again"),
           false;
  return true;
}
}  // namespace

// Any picture of the reference's size (a page-drawn variant's, say), and the same
// frame drawn in the debug view 'triangles' (or null: no depth-order figures).
EXPORT int easel_picture_error(const uint32_t* picture, const uint32_t* ids, double* out) {
  if (!picture || !out) return fail("picture_error: no picture or no output given");
  if (!reference_fits("picture_error")) return -1;
  return error_out(picture, ids, out);
}

// The pipeline's frame in colour buffer `target`, drawn with the current options
// by the C++ stages. The same frame is drawn again in the debug view 'triangles'
// into the other colour buffer (overwriting it), then once more into `target`, so
// that the depth and overdraw buffers and the statistics are the measured frame's.
EXPORT int easel_error(int target, double* out) {
  if (!out) return fail("error: no output given");
  if (target < 0 || target > 1) return fail("error: target must be 0 or 1");
  if (!between_frames("error") || !reference_fits("error")) return -1;
  if (g_pipeline.options.shading == Shading::Wireframe) return fail("error: a wireframe frame has no reference");
  const Debug debug = g_pipeline.options.debug;
  g_pipeline.options.debug = Debug::Triangles;
  const int drawn = easel_render(1 - target);
  g_pipeline.options.debug = debug;
  if (drawn || easel_render(target)) return -1;
  return error_out(g_pipeline.colorBuffer(target), g_pipeline.colorBuffer(1 - target), out);
}

// ---- The pixel inspector ----

#include "pipeline/inspect.h"

namespace {
std::string g_inspection;

// Whether every number of the draw list lies within the streams the inspector reads
// by it. A frame drawn by the reference stages, or checked after a student's, always
// holds; one the page ended early, or drew whole with its own renderer, may not.
bool draw_list_fits(const Frame& f) {
  const size_t n = f.screenZ.size();
  const auto holds = [n](const Stream<float>& s, size_t width) { return s.empty() || s.size() >= width * n; };
  if (f.screenXY.size() < 2 * n || f.screenInvW.size() < n || f.position.size() < 3 * n || !holds(f.normal, 3) ||
      !holds(f.color, 3) || !holds(f.uv, 2) || !holds(f.tangent, 3) || f.drawTris.size() != 3 * f.drawIds.size())
    return false;
  const uint32_t T = f.list->triangleCount();
  if (f.options->shading == Shading::Flat && f.faceColor.size() < 3 * size_t(T)) return false;
  const bool textured = f.options->shading == Shading::Textured || f.options->shading == Shading::Bump;
  if (textured && f.texture && f.uv.empty()) return false;
  for (uint32_t v : f.drawTris)
    if (v >= n) return false;
  for (uint32_t t : f.drawIds)
    if (t >= T) return false;
  return true;
}

// Why the last frame has no pixel story to tell, or null.
const char* uninspectable(const Frame& f) {
  if (!f.options) return "no frame has been drawn yet";
  if (!g_framed.own) return "the last frame was drawn by the page's renderer, not the stages";
  if (g_framed.geometry != g_scene.version || g_framed.texture != g_scene.textureVersion)
    return "the scene changed since the last frame (a model, mesh, object or texture); draw one first";
  if (f.options->shading == Shading::Wireframe) return "a wireframe frame draws no triangles";
  if (f.options->debug != Debug::None) return "a debug view is on; inspect a frame drawn without one";
  if (f.options->raster != RasterVariant::HalfSpace)
    return "the story is the half-space raster's; the frame used 'dda'";
  if (f.target.width != g_pipeline.options.width || f.target.height != g_pipeline.options.height)
    return "the size changed since the last frame; draw one first";
  if (!draw_list_fits(f)) return "the last frame's draw list does not fit its streams; draw a whole frame first";
  return nullptr;
}
}  // namespace

EXPORT const char* easel_inspect(int x, int y) {
  if (in_frame()) return fail("inspect: a frame is being drawn"), nullptr;
  const Frame& f = g_pipeline.frame();
  if (const char* why = uninspectable(f)) return fail(std::string("inspect: ") + why), nullptr;
  if (x < 0 || y < 0 || x >= f.target.width || y >= f.target.height)
    return fail("inspect: pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                std::to_string(f.target.width) + "x" + std::to_string(f.target.height) + " picture"),
           nullptr;
  g_inspection = inspect_pixel(f, x, y);
  return g_inspection.c_str();
}
