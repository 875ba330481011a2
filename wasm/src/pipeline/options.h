// Everything the page can set about how a frame is drawn.
#pragma once
#include <cstdint>

namespace easel {

enum class Stage : int { Object = 0, World = 1, View = 2, Screen = 3, Raster = 4 };
constexpr int kStageCount = 5;
// The names docs/design.md gives the stages, used in every message about one.
constexpr const char* kStageNames[kStageCount] = {"object", "world", "view", "screen", "raster"};

enum class Shading : int { Wireframe = 0, Flat = 1, Gouraud = 2, Phong = 3, Textured = 4, Bump = 5 };
// Raster variants in C++. The Canvas 2D baseline lives in the page and reads the
// screen stage's output, so it has no number here.
enum class RasterVariant : int { DDA = 0, HalfSpace = 1 };
enum class Debug : int { None = 0, Overdraw = 1, Depth = 2, Normals = 3, Triangles = 4 };
enum class Projection : int { Perspective = 0, Orthographic = 1 };
// Window depth: standard, 0 at the near plane and 1 at the far one, nearer is less;
// or reversed, 1 at the near plane and 0 at the far one, nearer is greater, which
// puts a float's dense range near 0 where perspective crowds the far depths.
enum class DepthMode : int { Standard = 0, Reversed = 1 };

struct Camera {
  float eye[3] = {0, 0, 3};
  float target[3] = {0, 0, 0};
  float up[3] = {0, 1, 0};
  float fovY = 45;          // degrees
  float orthoHeight = 0;    // orthographic: the height seen; 0 takes what fovY sees at the target
  float near = 0, far = 0;  // 0: fitted to the scene's bounds
  Projection projection = Projection::Perspective;
};

struct Options {
  int width = 800, height = 600;
  Shading shading = Shading::Gouraud;
  RasterVariant raster = RasterVariant::HalfSpace;
  bool zbuffer = true;
  DepthMode depth = DepthMode::Standard;
  bool cull = true;
  Debug debug = Debug::None;
  Camera camera;
  uint32_t background = 0xff2a2420;  // RGBA8 as stored: a dark blue-grey
  int threads = 1;                   // the reference stages' loops', at most available_threads() (core/threads.h)
};

// The streams named in docs/design.md, as bits; the pipeline allocates only those the
// active stages declare.
enum StreamBit : uint32_t {
  kPosition = 1u << 0,
  kNormal = 1u << 1,
  kColor = 1u << 2,
  kUV = 1u << 3,
  kTangent = 1u << 4,
  kDepth = 1u << 5,
};

}  // namespace easel
