// Fuzz target: the C API (api.h) driven as the page drives it, in a sequence of
// calls the input chooses, with arguments it chooses, sane and not (NaN, sizes and
// enumerations out of range): models (built-in files, shapes, meshes, the input's
// own bytes), objects and their transforms, options, camera, lights, material,
// textures, frames stage by stage with some stages left to "the page" (skipped,
// or their streams written through easel_frame_stream, then easel_check_stage),
// frames for an outside renderer, the reference and its error, and every figure
// read back. Every refusal must come with a message.
//
// Then a frame is drawn twice. Neither may leave NaN in the depth buffer, and the
// second, identical to the first, must allocate nothing: every malloc and operator
// new on this thread is counted through the sanitizer's allocation hook.
#include <sanitizer/allocator_interface.h>
#include <sanitizer/asan_interface.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "api.h"
#include "fuzz.h"
#include "pipeline/lighting.h"
#include "pipeline/options.h"
#include "values.h"

namespace {

// ---- Allocations --------------------------------------------------------------

thread_local bool t_counting = false;
uint64_t g_allocations = 0;

void count_malloc(const volatile void*, size_t) {
  if (t_counting) ++g_allocations;
}
void ignore_free(const volatile void*) {}

// The allocations that `draw` makes on this thread.
template <class Draw>
uint64_t allocations_in(Draw draw) {
  const uint64_t before = g_allocations;
  t_counting = true;
  draw();
  t_counting = false;
  return g_allocations - before;
}

// ---- Calls --------------------------------------------------------------------

// The memory a pointer the API returned is said to hold, as the page reads it:
// every byte of it must be there (one check over the whole region).
void require_whole(const void* p, size_t bytes) {
  FUZZ_REQUIRE(!p || !__asan_region_is_poisoned(const_cast<void*>(p), bytes),
               "a pointer the API returned does not hold the " + std::to_string(bytes) + " bytes it should");
}

template <class T>
void require_no_nan(const char* what, const T* a, size_t n) {
  for (size_t i = 0; a && i < n; ++i)
    FUZZ_REQUIRE(!std::isnan(a[i]), std::string(what) + "[" + std::to_string(i) + "] is NaN");
}

// Calls made for what they may do wrong, not for what they return.
template <class... T>
void discard(T...) {}

// A call's status: 0, or -1 with a message.
void answered(int status, const char* call) {
  FUZZ_REQUIRE(status == 0 || status == -1, std::string(call) + " returned " + std::to_string(status));
  FUZZ_REQUIRE(status == 0 || *easel_last_error(), std::string(call) + " refused with no message");
}
#define CALL(expression) answered((expression), #expression)

struct Vec3 {
  float v[3];
};

Vec3 some_vec3(FuzzedDataProvider& in, float range) {
  return {
      {fuzz::some_float(in, -range, range), fuzz::some_float(in, -range, range), fuzz::some_float(in, -range, range)}};
}

// Around the valid range [0, count), and past both ends.
int some_choice(FuzzedDataProvider& in, int count) { return in.ConsumeIntegralInRange(-1, count); }

const char* const kShapes[] = {"tetrahedron", "cube", "cylinder", "cone", "sphere", "torus", "teapot", "icosahedron"};
const char* const kTextures[] = {"checker", "bricks", "noise", "marble"};

// Small model files in each format the loaders read.
const char kObj[] =
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -1/-1/-1 -2/-2/-1 -4/-4/-1\n";
const char kObjColors[] =
    "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 0 0 1 1 1 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";
const char kPly[] =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float s\nproperty float t\n"
    "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0 255 0 0 0 0\n1 0 0 0 255 0 1 0\n1 1 0 0 0 255 1 1\n0 1 1 255 255 255 0 1\n3 0 1 2\n4 0 2 3 1\n";
const char* const kModels[] = {kObj, kObjColors, kPly};

// ---- The scene ----------------------------------------------------------------

// Tessellations and sizes past the limits; inside them, small ones, so that a
// frame stays quick.
const int kTooSmallOrLarge[] = {-1, 0, 257, 4097};

void load_shape(FuzzedDataProvider& in) {
  const char* name = in.PickValueInArray(kShapes);
  const bool sane = in.ConsumeIntegralInRange(0, 7) != 0;
  CALL(easel_load_shape(name, sane ? in.ConsumeIntegralInRange(0, 10) : in.PickValueInArray(kTooSmallOrLarge)));
}

void load_builtin(FuzzedDataProvider& in) {
  const char* model = in.PickValueInArray(kModels);
  CALL(easel_load_model(reinterpret_cast<const uint8_t*>(model), uint32_t(std::strlen(model))));
}

void load_bytes(FuzzedDataProvider& in) {
  const std::vector<uint8_t> bytes = in.ConsumeBytes<uint8_t>(in.ConsumeIntegralInRange(0, 2048));
  CALL(easel_load_model(bytes.data(), uint32_t(bytes.size())));
}

void load_mesh(FuzzedDataProvider& in) {
  const uint32_t V = in.ConsumeIntegralInRange(1, 24), T = in.ConsumeIntegralInRange(1, 24);
  std::vector<float> positions(3 * V), normals(3 * V), colors(3 * V), uvs(2 * V);
  for (float& p : positions) p = fuzz::some_float(in, -2, 2);
  for (float& n : normals) n = fuzz::some_float(in, -1, 1);
  for (float& c : colors) c = fuzz::some_float(in, 0, 1);
  for (float& t : uvs) t = fuzz::some_float(in, -2, 2);
  std::vector<uint32_t> indices(3 * T);
  for (uint32_t& i : indices) i = in.ConsumeIntegralInRange<uint32_t>(0, V);  // V itself is one past the last
  CALL(easel_load_mesh(positions.data(), V, indices.data(), T, in.ConsumeBool() ? normals.data() : nullptr,
                       in.ConsumeBool() ? colors.data() : nullptr, in.ConsumeBool() ? uvs.data() : nullptr));
}

// At most a few objects: every one is drawn in every frame.
void add_object(FuzzedDataProvider&) {
  if (easel_object_count() < 4) {
    const int object = easel_add_object();
    answered(object < 0 ? object : 0, "easel_add_object()");
  }
}

void transform_object(FuzzedDataProvider& in) {
  const uint32_t object = in.ConsumeIntegralInRange(0, 4);
  const Vec3 a = some_vec3(in, 3), b = some_vec3(in, 360), c = some_vec3(in, 3);
  if (in.ConsumeBool()) CALL(easel_set_object_transform(object, a.v, b.v, c.v));
  else CALL(easel_set_world_transform(object, b.v, c.v));
}

// ---- Options ------------------------------------------------------------------

void set_size(FuzzedDataProvider& in) {
  const bool sane = in.ConsumeIntegralInRange(0, 7) != 0;
  const int w = sane ? in.ConsumeIntegralInRange(1, 96) : in.PickValueInArray(kTooSmallOrLarge);
  const int h = sane ? in.ConsumeIntegralInRange(1, 72) : in.PickValueInArray(kTooSmallOrLarge);
  CALL(easel_set_size(w, h));
}

void set_enumeration(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 6)) {
    case 0: CALL(easel_set_shading(some_choice(in, EASEL_SHADING_COUNT))); break;
    case 1: CALL(easel_set_raster(some_choice(in, EASEL_RASTER_COUNT))); break;
    case 2: CALL(easel_set_debug(some_choice(in, EASEL_DEBUG_COUNT))); break;
    case 3: CALL(easel_set_zbuffer(some_choice(in, 2))); break;
    case 4: CALL(easel_set_cull(some_choice(in, 2))); break;
    case 5: CALL(easel_set_depth(some_choice(in, EASEL_DEPTH_COUNT))); break;
    default: CALL(easel_set_background(in.ConsumeIntegral<uint32_t>()));
  }
}

void set_camera(FuzzedDataProvider& in) {
  const Vec3 eye = some_vec3(in, 8), target = some_vec3(in, 2), up = some_vec3(in, 1);
  const float fov = fuzz::some_float(in, 1, 179), ortho = in.ConsumeBool() ? 0 : fuzz::some_float(in, 0, 8);
  const bool fit = in.ConsumeBool();
  const float near = fit ? 0 : fuzz::some_float(in, 0, 2), far = fit ? 0 : fuzz::some_float(in, 0, 100);
  CALL(easel_set_camera(eye.v, target.v, up.v, fov, ortho, near, far, some_choice(in, EASEL_PROJECTION_COUNT)));
}

void set_material(FuzzedDataProvider& in) {
  const float albedo[3] = {fuzz::some_float(in, 0, 1), fuzz::some_float(in, 0, 1), fuzz::some_float(in, 0, 1)};
  const float ka = fuzz::some_float(in, 0, 1), kd = fuzz::some_float(in, 0, 1), ks = fuzz::some_float(in, 0, 1);
  CALL(easel_set_material(albedo, ka, kd, ks, fuzz::some_float(in, 1, 256)));
}

// 7 floats a light: kind, direction or position, colour.
void set_lights(FuzzedDataProvider& in) {
  const int count = some_choice(in, easel::kMaxLights + 1);
  std::vector<float> data(7 * easel::kMaxLights);
  for (int i = 0; i < easel::kMaxLights; ++i) {
    data[7 * i] = float(in.ConsumeIntegralInRange<int>(0, EASEL_LIGHT_KIND_COUNT));
    for (int k = 1; k < 4; ++k) data[7 * i + k] = fuzz::some_float(in, -5, 5);
    for (int k = 4; k < 7; ++k) data[7 * i + k] = fuzz::some_float(in, 0, 1);
  }
  CALL(easel_set_lights(data.data(), count));
}

void set_texture(FuzzedDataProvider& in) {
  if (in.ConsumeBool()) {
    const char* name = in.PickValueInArray(kTextures);
    const bool sane = in.ConsumeIntegralInRange(0, 7) != 0;
    CALL(easel_make_texture(name, sane ? in.ConsumeIntegralInRange(1, 32) : in.PickValueInArray(kTooSmallOrLarge)));
    return;
  }
  const int w = in.ConsumeIntegralInRange(1, 8), h = in.ConsumeIntegralInRange(1, 8);
  std::vector<uint8_t> rgba = in.ConsumeBytes<uint8_t>(size_t(4) * w * h);
  rgba.resize(size_t(4) * w * h);
  CALL(easel_set_texture_rgba(rgba.data(), w, h));
  CALL(easel_set_sampler(some_choice(in, EASEL_FILTER_COUNT), some_choice(in, EASEL_WRAP_COUNT)));
}

// ---- Frames -------------------------------------------------------------------

// What the page's own code for a stage may do to the frame: resize streams and
// write any bits into them. The triangle list's streams are read only.
void write_streams(FuzzedDataProvider& in) {
  for (int writes = in.ConsumeIntegralInRange(0, 6); writes > 0; --writes) {
    const int id = in.ConsumeIntegralInRange(0, EASEL_STREAM_COUNT - 1);
    const uint32_t length = easel_frame_stream_length(id);
    if (in.ConsumeIntegralInRange(0, 7) == 0) {
      if (!easel_frame_stream_resize(id, in.ConsumeIntegralInRange<uint32_t>(0, length + 16)))
        FUZZ_REQUIRE(*easel_last_error(), "easel_frame_stream_resize refused with no message");
    } else if (id < EASEL_STREAM_LIST_POSITION && length > 0) {
      uint32_t bits = in.ConsumeIntegral<uint32_t>();
      if (in.ConsumeBool()) {
        const float f = fuzz::any_float(in);
        std::memcpy(&bits, &f, 4);
      }
      // Every writable stream has 4-byte elements (float, int32 or uint32).
      std::memcpy(static_cast<uint8_t*>(easel_frame_stream(id)) +
                      4 * size_t(in.ConsumeIntegralInRange<uint32_t>(0, length - 1)),
                  &bits, 4);
    }
  }
}

// Everything a stage written in JavaScript reads: each stream whole, as the page
// wraps it in a typed array, and the frame's constants.
void read_frame(FuzzedDataProvider& in) {
  for (int id = -1; id <= EASEL_STREAM_COUNT; ++id)
    require_whole(easel_frame_stream(id), 4 * size_t(easel_frame_stream_length(id)));
  require_whole(easel_frame_matrix(in.ConsumeIntegralInRange<uint32_t>(0, 12)), 16 * sizeof(float));
  const uint32_t object = in.ConsumeIntegralInRange<uint32_t>(0, 4);
  discard(easel_frame_object_first_vertex(object), easel_frame_object_vertex_count(object), easel_frame_object_count());
  float transform[15], light[7], material[8], camera[13];
  discard(easel_frame_object_transform(object, transform), easel_frame_light(in.ConsumeIntegralInRange(-1, 4), light));
  easel_frame_material(material);
  easel_frame_camera(camera);
  const size_t texels = size_t(easel_texture_width()) * easel_texture_height();
  require_whole(easel_frame_texels(), 4 * texels);
  require_whole(easel_frame_height_map(), sizeof(float) * texels);
  discard(easel_screen_vertex_count(), easel_draw_count(), easel_draw_tris(), easel_draw_ids(), easel_screen_xy(),
          easel_face_colors(), easel_vertex_colors());
}

// After a frame, what it drew, as the page reads it: both colour buffers (the
// page draws into them by turns), the depth and overdraw buffers; no NaN depth.
void read_picture() {
  const size_t pixels = size_t(easel_width()) * easel_height();
  require_whole(easel_color_buffer(0), 4 * pixels);
  require_whole(easel_color_buffer(1), 4 * pixels);
  require_whole(easel_overdraw_buffer(), 2 * pixels);
  require_no_nan("depth", easel_depth_buffer(), pixels);
}

// Each stage is the reference's, or the page's own (the reference skipped, the
// streams perhaps written) followed by the contract check; a stage that fails it
// ends the frame, as on the page. Now and then a call out of order, which must be
// refused.
void frame(FuzzedDataProvider& in) {
  if (easel_frame_begin(in.ConsumeIntegralInRange(0, 2)) != 0) {
    answered(-1, "easel_frame_begin");
    return;
  }
  for (int stage = 0; stage < EASEL_STAGE_COUNT; ++stage) {
    const int how = in.ConsumeIntegralInRange(0, 3);
    if (how == 0) {
      write_streams(in);
      if (easel_check_stage(stage) != 0) {
        answered(-1, "easel_check_stage");
        break;
      }
    } else {
      CALL(easel_run_stage(stage));
    }
    if (how == 3) {
      FUZZ_REQUIRE(easel_run_stage(in.ConsumeIntegralInRange(-1, stage)) == -1, "a stage ran twice in a frame");
      FUZZ_REQUIRE(easel_set_size(32, 32) == -1, "easel_set_size changed the size during a frame");
    }
    read_frame(in);
  }
  CALL(easel_frame_end());
  read_picture();
}

// A frame the page's own renderer draws whole: no stage may run in it.
void outside_frame(FuzzedDataProvider& in) {
  if (easel_frame_begin_outside(in.ConsumeIntegralInRange(0, 2)) != 0) {
    answered(-1, "easel_frame_begin_outside");
    return;
  }
  FUZZ_REQUIRE(easel_run_stage(EASEL_STAGE_RASTER) == -1, "a stage ran in an outside frame");
  read_frame(in);
  CALL(easel_frame_end());
}

void reference(FuzzedDataProvider& in) {
  if (easel_reference_render() != 0) {
    answered(-1, "easel_reference_render");
    return;
  }
  require_no_nan("reference depth", easel_reference_depth(),
                 size_t(easel_reference_width()) * easel_reference_height());
  require_whole(easel_reference_screen_xy(), 2 * sizeof(double) * easel_reference_vertex_count());
  double figures[10];
  easel_reference_probe(in.ConsumeIntegralInRange(-1, 96), in.ConsumeIntegralInRange(-1, 72), figures);
  // easel_error draws into both colour buffers, which are then a picture of the
  // reference's size that easel_picture_error can measure, as the page's are.
  if (easel_error(in.ConsumeIntegralInRange(-1, 2), figures) != 0) {
    answered(-1, "easel_error");
    return;
  }
  CALL(easel_picture_error(easel_color_buffer(0), in.ConsumeBool() ? easel_color_buffer(1) : nullptr, figures));
}

// The figures the page reads between frames, the mesh, and gzip on its own.
void read_back(FuzzedDataProvider& in) {
  float bounds[6];
  easel_scene_bounds(bounds);
  discard(easel_stat_triangles_in(), easel_stat_triangles_drawn(), easel_stat_pixels_written(),
          easel_stat_allocations(), easel_stat_streams(), easel_stat_stream_bytes(), easel_heap_bytes(),
          easel_frame_clear_ms(), easel_texture_sampler(),
          easel_scene_version(in.ConsumeIntegralInRange<int>(-1, EASEL_SCENE_PART_COUNT)));
  const size_t V = easel_mesh_vertex_count();
  require_whole(easel_mesh_positions(), 12 * V);
  require_whole(easel_mesh_indices(), 12 * size_t(easel_mesh_triangle_count()));
  require_whole(easel_texture_texels(), 4 * size_t(easel_texture_width()) * easel_texture_height());
  const std::vector<uint8_t> gz = in.ConsumeBytes<uint8_t>(in.ConsumeIntegralInRange(0, 256));
  if (easel_gunzip(gz.data(), uint32_t(gz.size()), in.ConsumeIntegralInRange<uint32_t>(0, 1 << 16)) < 0)
    answered(-1, "easel_gunzip");
}

// The pixel inspector on whatever frame was drawn last (or none, or one that failed):
// a JSON object, or null with a message.
void inspect(FuzzedDataProvider& in) {
  const char* story = easel_inspect(in.ConsumeIntegralInRange(-1, 96), in.ConsumeIntegralInRange(-1, 72));
  if (!story) {
    answered(-1, "easel_inspect");
    return;
  }
  const size_t n = std::strlen(story);
  FUZZ_REQUIRE(n >= 2 && story[0] == '{' && story[n - 1] == '}', "easel_inspect gave something other than an object");
}

using Op = void (*)(FuzzedDataProvider&);
const Op kOps[] = {load_shape, load_builtin,    load_bytes, load_mesh,    add_object, transform_object,
                   set_size,   set_enumeration, set_camera, set_material, set_lights, set_texture,
                   frame,      outside_frame,   reference,  read_back,    inspect};

// Every input starts from the same state. The texture is set too: the API has no
// call that takes one away.
void reset() {
  const easel::Options o;
  const easel::Material m;
  CALL(easel_set_lights(nullptr, 0));  // the next model brings the default lights
  CALL(easel_load_shape("cube", 0));
  CALL(easel_set_size(64, 48));
  CALL(easel_set_shading(int(o.shading)));
  CALL(easel_set_raster(int(o.raster)));
  CALL(easel_set_debug(int(o.debug)));
  CALL(easel_set_zbuffer(o.zbuffer));
  CALL(easel_set_cull(o.cull));
  CALL(easel_set_background(o.background));
  const easel::Camera& c = o.camera;
  CALL(easel_set_camera(c.eye, c.target, c.up, c.fovY, c.orthoHeight, c.near, c.far, int(c.projection)));
  CALL(easel_set_material(&m.albedo.x, m.ambient, m.diffuse, m.specular, m.shininess));
  CALL(easel_make_texture("checker", 8));
  CALL(easel_set_sampler(EASEL_FILTER_BILINEAR, EASEL_WRAP_REPEAT));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  __sanitizer_install_malloc_and_free_hooks(count_malloc, ignore_free);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  reset();
  for (int calls = 0; calls < 24 && in.remaining_bytes() > 0; ++calls) in.PickValueInArray(kOps)(in);
  CALL(easel_render(0));
  read_picture();
  int status = 0;
  const uint64_t allocations = allocations_in([&] { status = easel_render(0); });
  CALL(status);
  read_picture();
  FUZZ_REQUIRE(allocations == 0,
               "the second of two identical frames made " + std::to_string(allocations) +
                   " allocations (easel_stat_allocations: " + std::to_string(easel_stat_allocations()) + ")");
  return 0;
}
