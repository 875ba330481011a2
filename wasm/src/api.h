// The C API of the module, declared once: every function the page, the tests and
// the native check call, and every enumeration whose numbers cross the boundary.
// api.cpp defines them and checks every argument (docs/design.md, house rule 4);
// tools/check.cpp calls them natively; web/src/engine/easel-module.ts types them
// for TypeScript, and tests/unit/c-api.test.ts checks that the three and the built
// module name the same functions and the same numbers.
//
// Every function that can refuse its input returns 0 (or a pointer) on success, and
// -1 (or null) with a message that easel_last_error() returns.
#pragma once

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// ---- Enumerations: each ends in its count ------------------------------------
enum easel_stage {
  EASEL_STAGE_OBJECT,
  EASEL_STAGE_WORLD,
  EASEL_STAGE_VIEW,
  EASEL_STAGE_SCREEN,
  EASEL_STAGE_RASTER,
  EASEL_STAGE_COUNT
};
enum easel_shading {
  EASEL_SHADING_WIREFRAME,
  EASEL_SHADING_FLAT,
  EASEL_SHADING_GOURAUD,
  EASEL_SHADING_PHONG,
  EASEL_SHADING_TEXTURED,
  EASEL_SHADING_BUMP,
  EASEL_SHADING_COUNT
};
// The raster variants in C++; the page's baselines (Canvas 2D, WebGL2) have none.
enum easel_raster { EASEL_RASTER_DDA, EASEL_RASTER_HALFSPACE, EASEL_RASTER_COUNT };
enum easel_debug {
  EASEL_DEBUG_NONE,
  EASEL_DEBUG_OVERDRAW,
  EASEL_DEBUG_DEPTH,
  EASEL_DEBUG_NORMALS,
  EASEL_DEBUG_TRIANGLES,
  EASEL_DEBUG_COUNT
};
enum easel_projection { EASEL_PROJECTION_PERSPECTIVE, EASEL_PROJECTION_ORTHOGRAPHIC, EASEL_PROJECTION_COUNT };
// easel_set_depth: window depth 0 near and 1 far (standard), or 1 near and 0 far.
enum easel_depth { EASEL_DEPTH_STANDARD, EASEL_DEPTH_REVERSED, EASEL_DEPTH_COUNT };
enum easel_filter { EASEL_FILTER_NEAREST, EASEL_FILTER_BILINEAR, EASEL_FILTER_COUNT };
enum easel_wrap { EASEL_WRAP_REPEAT, EASEL_WRAP_CLAMP, EASEL_WRAP_COUNT };
// easel_set_lights: 7 floats a light, the first its kind.
enum easel_light_kind { EASEL_LIGHT_KIND_DIRECTIONAL, EASEL_LIGHT_KIND_POINT, EASEL_LIGHT_KIND_COUNT };
// easel_scene_version: what a renderer that keeps its own copy of the scene watches.
enum easel_scene_part { EASEL_SCENE_PART_GEOMETRY, EASEL_SCENE_PART_TEXTURE, EASEL_SCENE_PART_COUNT };
// The frame's streams by number (easel_frame_stream): the vertex streams (float),
// the face colours (3 floats a list triangle), the visible triangles' numbers, the
// screen vertices, the draw list, and the assembled list, which is read only.
enum easel_stream {
  EASEL_STREAM_POSITION,
  EASEL_STREAM_NORMAL,
  EASEL_STREAM_COLOR,
  EASEL_STREAM_UV,
  EASEL_STREAM_TANGENT,
  EASEL_STREAM_FACE_COLOR,
  EASEL_STREAM_VISIBLE,
  EASEL_STREAM_SCREEN_XY,
  EASEL_STREAM_SCREEN_Z,
  EASEL_STREAM_SCREEN_INV_W,
  EASEL_STREAM_DRAW_TRIS,
  EASEL_STREAM_DRAW_IDS,
  EASEL_STREAM_LIST_POSITION,
  EASEL_STREAM_LIST_NORMAL,
  EASEL_STREAM_LIST_INDEX,
  EASEL_STREAM_LIST_COLOR,
  EASEL_STREAM_LIST_UV,
  EASEL_STREAM_COUNT
};

// ---- Errors ------------------------------------------------------------------
const char* easel_last_error(void);

// ---- The scene: shapes, models, meshes and objects ---------------------------
int easel_load_shape(const char* name, int tessellation);
int easel_load_model(const uint8_t* bytes, uint32_t size);
// What the last load that succeeded passed over (an OBJ face naming a normal or
// texture coordinate the file lacks, say), one warning a line; "" when none, and
// after a shape or a mesh.
const char* easel_last_warnings(void);
uint32_t easel_mesh_vertex_count(void);
uint32_t easel_mesh_triangle_count(void);
const float* easel_mesh_positions(void);
const float* easel_mesh_normals(void);
const float* easel_mesh_colors(void);
const float* easel_mesh_uvs(void);
const uint32_t* easel_mesh_indices(void);
int easel_load_mesh(const float* positions, uint32_t vertices, const uint32_t* indices, uint32_t triangles,
                    const float* normals, const float* colors, const float* uvs);
uint32_t easel_object_count(void);
int easel_add_object(void);
int easel_set_object_transform(uint32_t object, const float* scale, const float* rotate, const float* translate);
int easel_set_world_transform(uint32_t object, const float* rotate, const float* translate);
void easel_scene_bounds(float* out);

// ---- Options, between frames -------------------------------------------------
int easel_set_size(int width, int height);
int easel_set_shading(int s);
int easel_set_raster(int r);
int easel_set_debug(int d);
int easel_set_zbuffer(int on);
int easel_set_depth(int mode);
int easel_set_cull(int on);
// The threads the reference stages draw on: 1 to easel_available_threads(), which is
// 1 in the module without shared memory. A frame on N threads is the frame on 1, to
// the bit.
int easel_available_threads(void);
int easel_set_threads(int threads);
int easel_set_background(uint32_t rgba);
int easel_set_camera(const float* eye, const float* target, const float* up, float fovY, float orthoHeight, float near,
                     float far, int projection);
int easel_set_material(const float* albedo, float ambient, float diffuse, float specular, float shininess);
int easel_set_lights(const float* data, int count);
int easel_set_texture_rgba(const uint8_t* rgba, int width, int height);
int easel_set_sampler(int filter, int wrap);

// ---- Frames: begin, the stages in order, end; or all at once -----------------
int easel_frame_begin(int target);
int easel_run_stage(int stage);
// The object, world and view stages' reference variants as one pass, one model-view
// transform per object composed in double; only as a frame's first stages.
int easel_run_model_view(void);
int easel_frame_end(void);
int easel_frame_begin_outside(int target);
int easel_render(int target);

// ---- The framebuffers and the last frame's figures ---------------------------
uint32_t* easel_color_buffer(int target);
uint32_t* easel_frame_color(void);
const float* easel_depth_buffer(void);
const uint16_t* easel_overdraw_buffer(void);
int easel_width(void);
int easel_height(void);
uint32_t easel_stat_triangles_in(void);
uint32_t easel_stat_triangles_drawn(void);
double easel_stat_pixels_written(void);
uint32_t easel_stat_allocations(void);
uint32_t easel_stat_streams(void);
double easel_stat_stream_bytes(void);
// How many threads the last frame's raster stage drew on.
int easel_stat_threads(void);
double easel_heap_bytes(void);
// The milliseconds the frame begun last spent clearing its buffers (part of easel_frame_begin).
double easel_frame_clear_ms(void);

// ---- The frame's streams and constants, for stages written in JavaScript -----
void* easel_frame_stream(int id);
uint32_t easel_frame_stream_length(int id);
void* easel_frame_stream_resize(int id, uint32_t n);
const float* easel_frame_matrix(uint32_t which);
uint32_t easel_frame_object_count(void);
uint32_t easel_frame_object_first_vertex(uint32_t i);
uint32_t easel_frame_object_vertex_count(uint32_t i);
int easel_frame_object_transform(uint32_t i, float* out);
int easel_frame_light(int i, float* out);
const uint32_t* easel_frame_texels(void);
const float* easel_frame_height_map(void);
void easel_frame_material(float* out);
void easel_frame_camera(float* out);
int easel_check_stage(int stage);

// ---- The screen stage's output, for renderers outside the module -------------
uint32_t easel_screen_vertex_count(void);
uint32_t easel_draw_count(void);
const uint32_t* easel_draw_tris(void);
const uint32_t* easel_draw_ids(void);
const int32_t* easel_screen_xy(void);
const float* easel_face_colors(void);
const float* easel_vertex_colors(void);

// ---- Textures ----------------------------------------------------------------
int easel_make_texture(const char* name, int size);
const uint32_t* easel_texture_texels(void);
int easel_texture_width(void);
int easel_texture_height(void);
int easel_texture_sampler(void);
uint32_t easel_scene_version(int which);

// ---- gzip on its own ---------------------------------------------------------
int32_t easel_gunzip(const uint8_t* bytes, uint32_t size, uint32_t max_bytes);
const uint8_t* easel_gunzip_result(void);

// ---- The exact reference and the error of a picture against it ---------------
int easel_reference_render(void);
const uint32_t* easel_reference_color(void);
const double* easel_reference_depth(void);
const uint16_t* easel_reference_coverage(void);
const uint32_t* easel_reference_ids(void);
int easel_reference_width(void);
int easel_reference_height(void);
uint32_t easel_reference_vertex_count(void);
const double* easel_reference_screen_xy(void);
int easel_reference_probe(int x, int y, double* out);
int easel_picture_error(const uint32_t* picture, const uint32_t* ids, double* out);
int easel_error(int target, double* out);

// ---- The pixel inspector -----------------------------------------------------
// The story of pixel (x, y), row 0 at the top, in the frame last drawn (with the
// half-space raster, between frames): JSON, kept until the next call; null with a
// message for a pixel outside the picture or a frame with no triangles to inspect.
const char* easel_inspect(int x, int y);
#ifdef __cplusplus
}
#endif
