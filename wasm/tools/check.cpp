// A stress check of the whole pipeline, driven only through the exported C API,
// the way the page drives it. Built natively with AddressSanitizer and
// UndefinedBehaviorSanitizer (make check); any sanitizer report fails the run.
//
// For every scene it draws (generated shapes, hand-made meshes with degenerate,
// sliver, huge, tiny and far-off triangles, under cameras chosen to be hard) and
// every option it sets, each frame is drawn three times, once each way the page
// can: easel_render(0), easel_render(1), and begin / five stages / end. After
// each frame:
//   - the call returned 0;
//   - the depth buffer, when there is one, holds no NaN;
//   - every pixel of the colour buffer has alpha 255;
//   - no vertex stream holds a NaN (read while the stage-by-stage frame is open);
//   - each reference stage passes the contract check (easel_check_stage) that
//     guards the stages after it when the page runs its own code in its place;
//   - every drawn triangle names screen vertices that exist, inside the guard band;
// and the third of the identical frames allocated nothing (house rule 1).
// Bad input must be refused: -1 and a message in easel_last_error().
//
// Prints one line per failed check (the first few of each kind in different
// scenes; all of them with EASEL_CHECK_PRINT_ALL=1) and a summary; the exit status is 1 when any check
// failed. A sanitizer report is a failed check too, printed after the report with
// what was being drawn.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sanitizer/common_interface_defs.h>

#include "api.h"

extern "C" {
// Sanitizer settings when none are given. AddressSanitizer stops at its first
// report. UndefinedBehaviorSanitizer reports every kind of UB once, with a stack,
// and carries on, so that one run lists them all; each report is a failed check
// (see __sanitizer_report_error_summary below), so the run still fails.
__attribute__((used)) const char* __asan_default_options() { return "halt_on_error=1:abort_on_error=0"; }
__attribute__((used)) const char* __ubsan_default_options() {
  return "halt_on_error=0:print_stacktrace=1:print_summary=1";
}
void __sanitizer_report_error_summary(const char* summary);
}

namespace {

// ---- Reporting ------------------------------------------------------------

std::string g_drawing = "(setting up)";  // what is being drawn, for a sanitizer's report

// One bug shows in many scenes under many settings. Failures are grouped by their
// reason (without its numbers); of each reason, the first failure in each of the
// first few scenes is printed, and the end sums every reason up. At most 300 lines
// in all; EASEL_CHECK_PRINT_ALL=1 prints every failure.
struct Kind {
  long count = 0, printed = 0;
  std::set<std::string> scenes;
};
long g_scenesPerKind = 6, g_maxPrinted = 300, g_printed = 0;
bool g_printAll = false;
long g_checks = 0, g_failures = 0, g_frames = 0;
std::map<std::string, Kind> g_kinds;

std::string without_numbers(const std::string& why) {
  std::string k;
  for (char c : why)
    if (!std::isdigit(static_cast<unsigned char>(c))) k += c;
    else if (k.empty() || k.back() != '#') k += '#';
  return k;
}

// The scene of a description: what comes before its size and camera.
std::string scene_of(const std::string& what) {
  const std::string s = what.substr(0, what.find(" camera="));
  return s.size() == what.size() ? s : s.substr(0, s.rfind(' '));
}

void fail(const std::string& what, const std::string& why) {
  ++g_failures;
  Kind& k = g_kinds[without_numbers(why)];
  ++k.count;
  const bool newScene = k.scenes.insert(scene_of(what)).second;
  if (!g_printAll && (!newScene || k.printed >= g_scenesPerKind || g_printed >= g_maxPrinted)) return;
  ++k.printed, ++g_printed;
  std::printf("FAIL %s: %s\n", what.c_str(), why.c_str());
}

void print_kinds() {
  if (g_kinds.empty()) return;
  std::printf("failures by reason:\n");
  for (const auto& k : g_kinds)
    std::printf("  %6ld in %3zu scenes: %s\n", k.second.count, k.second.scenes.size(), k.first.c_str());
  if (g_failures > g_printed) std::printf("(%ld failed checks not printed above)\n", g_failures - g_printed);
}

// The message is built only when the check fails: some checks run while a frame is
// open, and that frame's allocations are counted.
#define CHECK(ok, what, why)        \
  do {                              \
    ++g_checks;                     \
    if (!(ok)) fail((what), (why)); \
  } while (0)

std::string error_text() {
  const char* e = easel_last_error();
  return e ? e : "(null)";
}

}  // namespace

// Called by the sanitizers after each report, before AddressSanitizer ends the
// run: a failed check, named by what was being drawn. It must not allocate (the
// report may come in the middle of a frame, whose allocations are counted).
extern "C" void __sanitizer_report_error_summary(const char* summary) {
  ++g_failures;
  std::fflush(stdout);
  std::fprintf(stderr, "FAIL %s: %s\n", g_drawing.c_str(), summary);
  std::fflush(stderr);
}

namespace {

// ---- Options ----------------------------------------------------------------

const char* kShading[] = {"wireframe", "flat", "gouraud", "phong", "textured", "bump"};
const char* kRaster[] = {"dda", "halfspace"};
const char* kDebug[] = {"none", "overdraw", "depth", "normals", "triangles"};

// One combination of the per-frame switches, numbered 0..359. The z-buffer is off,
// on in the standard form or on reversed.
struct Switches {
  int shading, raster, zbuffer, depth, cull, debug;
};
constexpr int kSwitchCount = 6 * 2 * 3 * 2 * 5;

Switches switches(int i) {
  Switches s;
  s.shading = i % 6, i /= 6;
  s.raster = i % 2, i /= 2;
  s.zbuffer = i % 3 != 0, s.depth = i % 3 == 2 ? EASEL_DEPTH_REVERSED : EASEL_DEPTH_STANDARD, i /= 3;
  s.cull = i % 2, i /= 2;
  s.debug = i;
  return s;
}

std::string text(const Switches& s) {
  const char* z = !s.zbuffer ? "off" : s.depth == EASEL_DEPTH_REVERSED ? "reversed" : "on";
  return std::string(kShading[s.shading]) + " " + kRaster[s.raster] + " z" + z + " cull" + (s.cull ? "on" : "off") +
         " debug=" + kDebug[s.debug];
}

// ---- Cameras ------------------------------------------------------------------
// Given in units of the scene: eye = centre + R * eye, and so on, so that the same
// hard cases apply to a scene a millionth or a million units across.

struct CameraCase {
  const char* name;
  float eye[3], target[3], up[3];
  float fovY, orthoHeight, near, far;  // orthoHeight, near, far in units of R; 0 as the API means it
  int projection;
};

const CameraCase kCameras[] = {
    {"front", {0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 0},
    {"oblique", {2.1f, 1.4f, -2.6f}, {0, 0, 0}, {0, 1, 0}, 60, 0, 0, 0, 0},
    {"behind", {0, 0, -3}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 0},
    {"far-away", {0, 0, 1e5f}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 0},
    {"far-away-tight", {2.4e4f, 1.8e4f, 0}, {0, 0, 0}, {0, 0, 1}, 0.01f, 0, 3e4f - 2, 3e4f + 2, 0},
    {"inside", {0.05f, 0.02f, 0.1f}, {0.3f, -0.2f, -1}, {0, 1, 0}, 70, 0, 0, 0, 0},
    {"inside-near", {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 90, 0, 1e-4f, 10, 0},
    {"near-cuts", {0, 0, 1.6f}, {0, 0, 0}, {0, 1, 0}, 50, 0, 1.2f, 10, 0},
    {"near-cuts-oblique", {1.1f, 0.9f, 1.2f}, {0, 0, 0}, {0, 1, 0}, 50, 0, 1.3f, 6, 0},
    {"down-the-up", {0, 4, 1e-5f}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 0},
    {"up-the-up", {2e-5f, -4, -1e-5f}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 0},
    {"tiny-fov", {0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.001f, 0, 0, 0, 0},
    {"fov-179", {0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 179, 0, 0, 0, 0},
    {"fov-179-inside", {0.1f, 0.1f, 0.2f}, {0, 0, -1}, {1, 1, 0}, 179, 0, 0, 0, 0},
    {"ortho", {0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 1},
    {"ortho-oblique", {2, -1.5f, 2.5f}, {0, 0, 0}, {0, 0, 1}, 45, 2.5f, 0, 0, 1},
    {"ortho-inside", {0, 0, 0.2f}, {0, 0, -1}, {0, 1, 0}, 45, 0, 0, 0, 1},
    {"ortho-near-cuts", {0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 45, 3, 1.8f, 4, 1},
    {"ortho-down-the-up", {0, 5, 1e-5f}, {0, 0, 0}, {0, 1, 0}, 45, 0, 0, 0, 1},
    {"ortho-tiny-fov", {0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.001f, 0, 0, 0, 1},
};
constexpr int kCameraCount = int(sizeof kCameras / sizeof kCameras[0]);

// The scene's frame of reference for the cameras: centre and size.
struct Place {
  float centre[3] = {0, 0, 0};
  float R = 1;
};

long g_skipped = 0;

// 1: set; 0: skipped, because placing the camera in float at this scene's centre
// and size rounded it into a case the API rightly refuses (the view direction
// parallel to up); -1: refused.
int set_camera(const CameraCase& c, const Place& s) {
  float eye[3], target[3], d[3];
  for (int k = 0; k < 3; ++k) {
    eye[k] = s.centre[k] + s.R * c.eye[k];
    target[k] = s.centre[k] + s.R * c.target[k];
    d[k] = target[k] - eye[k];
  }
  const float* u = c.up;
  const double cx = double(d[1]) * u[2] - double(d[2]) * u[1], cy = double(d[2]) * u[0] - double(d[0]) * u[2],
               cz = double(d[0]) * u[1] - double(d[1]) * u[0];
  const double dd = std::sqrt(double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2]);
  const double uu = std::sqrt(double(u[0]) * u[0] + double(u[1]) * u[1] + double(u[2]) * u[2]);
  if (!(std::sqrt(cx * cx + cy * cy + cz * cz) > 1e-5 * dd * uu)) {
    ++g_skipped;
    return 0;
  }
  return easel_set_camera(eye, target, c.up, c.fovY, c.orthoHeight * s.R, c.near * s.R, c.far * s.R, c.projection) == 0
             ? 1
             : -1;
}

// ---- Drawing and checking one configuration ------------------------------------

// A frame drawn on one thread, kept to compare the same frame drawn on several with.
struct KeptFrame {
  std::vector<uint32_t> color;
  std::vector<float> depth;
  double pixelsWritten = 0;
} g_kept;

void keep_frame(int target) {
  const size_t pixels = size_t(easel_width()) * easel_height();
  const uint32_t* color = easel_color_buffer(target);
  const float* depth = easel_depth_buffer();
  g_kept.color.assign(color, color + pixels);
  if (depth) g_kept.depth.assign(depth, depth + pixels);
  else g_kept.depth.clear();
  g_kept.pixelsWritten = easel_stat_pixels_written();
}

// Bands of rows on threads draw the one-thread picture to the bit: colour, depth and
// the count of fragments written. Lines are drawn on one thread.
void same_as_kept(const std::string& what, int target, int threads) {
  const size_t pixels = g_kept.color.size();
  const uint32_t* color = easel_color_buffer(target);
  const float* depth = easel_depth_buffer();
  size_t differ = 0, first = 0;
  for (size_t p = 0; p < pixels; ++p) {
    const bool same =
        color[p] == g_kept.color[p] && (!depth || std::memcmp(&depth[p], &g_kept.depth[p], sizeof(float)) == 0);
    if (!same && differ++ == 0) first = p;
  }
  const int W = easel_width();
  CHECK(differ == 0, what,
        std::to_string(differ) + " pixels differ from the frame on one thread, the first at (" +
            std::to_string(first % W) + ", " + std::to_string(first / W) + ")");
  CHECK(easel_stat_threads() == threads, what, "drew on " + std::to_string(easel_stat_threads()) + " threads");
  CHECK(easel_stat_pixels_written() == g_kept.pixelsWritten, what,
        std::to_string(easel_stat_pixels_written()) + " fragments written, against " +
            std::to_string(g_kept.pixelsWritten) + " on one thread");
}

// |x|, |y| below this many subpixels: the guard band (2^14 pixels, 24.8 fixed
// point) the raster stage relies on, plus one pixel of rounding.
constexpr int64_t kGuardSubpixels = (int64_t(1) << 14) * 256 + 256;

void check_frame(const std::string& what, int target) {
  const int W = easel_width(), H = easel_height();
  const size_t pixels = size_t(W) * H;
  const uint32_t* color = easel_color_buffer(target);
  if (!color) {
    CHECK(false, what, "easel_color_buffer(" + std::to_string(target) + ") is null");
    return;
  }
  size_t badAlpha = 0, firstBad = 0;
  for (size_t p = 0; p < pixels; ++p)
    if ((color[p] >> 24) != 0xff && badAlpha++ == 0) firstBad = p;
  CHECK(badAlpha == 0, what,
        std::to_string(badAlpha) + " pixels with alpha != 255, the first at (" + std::to_string(firstBad % W) + ", " +
            std::to_string(firstBad / W) + ")");
  if (const float* depth = easel_depth_buffer()) {
    size_t nan = 0, firstNan = 0;
    for (size_t p = 0; p < pixels; ++p)
      if (std::isnan(depth[p]) && nan++ == 0) firstNan = p;
    CHECK(nan == 0, what,
          std::to_string(nan) + " NaN depths, the first at (" + std::to_string(firstNan % W) + ", " +
              std::to_string(firstNan / W) + ")");
  }
}

// What the stage-by-stage frame's streams held, gathered while the frame is open
// (without allocating: that frame's allocations are counted) and reported after.
// The vertex streams are frame streams EASEL_STREAM_POSITION..EASEL_STREAM_TANGENT, floats.
constexpr int kVertexStreams = EASEL_STREAM_TANGENT + 1;

struct StreamFindings {
  uint32_t nan[kVertexStreams] = {}, firstNan[kVertexStreams] = {}, length[kVertexStreams] = {};
  uint32_t draws = 0, screenVertices = 0, badIndex = 0, outside = 0;
  int32_t outsideXY[2] = {};
  bool missing = false;
};

const char* kStream[] = {"position", "normal", "color", "uv", "tangent"};

StreamFindings scan_streams() {
  StreamFindings r;
  for (int bit = 0; bit < kVertexStreams; ++bit) {
    const float* s = static_cast<const float*>(easel_frame_stream(bit));
    r.length[bit] = easel_frame_stream_length(bit);
    if (!s) continue;
    for (uint32_t i = 0; i < r.length[bit]; ++i)
      if (std::isnan(s[i]) && r.nan[bit]++ == 0) r.firstNan[bit] = i;
  }
  r.draws = easel_draw_count();
  r.screenVertices = easel_screen_vertex_count();
  const uint32_t* tris = easel_draw_tris();
  const int32_t* xy = easel_screen_xy();
  if (!r.draws) return r;
  if (!tris || !xy) {
    r.missing = true;
    return r;
  }
  for (uint32_t i = 0; i < 3 * r.draws; ++i) {
    const uint32_t v = tris[i];
    if (v >= r.screenVertices) {
      ++r.badIndex;
      continue;
    }
    const int64_t x = xy[2 * v], y = xy[2 * v + 1];
    if ((x < -kGuardSubpixels || x > kGuardSubpixels || y < -kGuardSubpixels || y > kGuardSubpixels) &&
        r.outside++ == 0)
      r.outsideXY[0] = xy[2 * v], r.outsideXY[1] = xy[2 * v + 1];
  }
  return r;
}

void report_streams(const std::string& what, const StreamFindings& r) {
  for (int bit = 0; bit < kVertexStreams; ++bit)
    CHECK(r.nan[bit] == 0, what,
          std::to_string(r.nan[bit]) + " NaN in stream " + kStream[bit] + ", the first at [" +
              std::to_string(r.firstNan[bit]) + "] of " + std::to_string(r.length[bit]));
  CHECK(!r.missing, what, std::to_string(r.draws) + " triangles to draw but no draw list or screen positions");
  CHECK(r.badIndex == 0, what,
        std::to_string(r.badIndex) + " drawn corners name a screen vertex past the last (" +
            std::to_string(r.screenVertices) + ")");
  CHECK(r.outside == 0, what,
        std::to_string(r.outside) + " drawn corners outside the guard band, the first at (" +
            std::to_string(r.outsideXY[0] / 256.0) + ", " + std::to_string(r.outsideXY[1] / 256.0) + ") pixels");
}

// Three identical frames: stage by stage (each stage's output checked by the
// contract), whole with the one-pass model-view (easel_render, into the other
// buffer), and stage by stage again, which must allocate nothing. The two ways may
// clip differently far from the origin (one pass rounds less), so the frame that
// must not allocate repeats the first.
void draw(const std::string& what, bool lines) {
  const int most = easel_available_threads();          // natively, every count up to the most there can be
  const int threads = 2 + int(g_frames % (most - 1));  // 2 to `most` bands of rows, in turn
  for (int way = 0; way < 4; ++way) {
    static const char* kWay[] = {"stages(0)", "render(1)", "stages(0) again", "stages(1) on threads"};
    const std::string at = what + " [" + kWay[way] + (way == 3 ? " " + std::to_string(threads) : "") + "]";
    if (way == 3) {
      keep_frame(0);
      easel_set_threads(threads);
    }
    g_drawing = at;  // before the frame begins: this may allocate
    ++g_frames;
    if (way == 1) {
      int rc = easel_render(1);
      CHECK(rc == 0, at, "returned " + std::to_string(rc) + ": " + error_text());
      if (rc) continue;
      check_frame(at, 1);
    } else {
      const int target = way == 3 ? 1 : 0;
      int rc = easel_frame_begin(target);
      CHECK(rc == 0, at, "frame_begin returned " + std::to_string(rc) + ": " + error_text());
      if (rc) continue;
      // Each reference stage's output must pass the contract check that the page
      // runs after a stage of its own: the next stage may be the page's.
      int failedStage = -1, refusedStage = -1;
      std::string contract;
      for (int stage = 0; stage < EASEL_STAGE_COUNT; ++stage) {
        if (easel_run_stage(stage) != 0 && failedStage < 0) failedStage = stage;
        if (easel_check_stage(stage) != 0 && refusedStage < 0) {
          refusedStage = stage;
          contract = error_text();  // allocates, but the frame has failed already
        }
      }
      const StreamFindings streams = scan_streams();
      rc = easel_frame_end();
      const uint32_t allocations = easel_stat_allocations();
      CHECK(failedStage < 0, at, "run_stage(" + std::to_string(failedStage) + ") failed: " + error_text());
      CHECK(refusedStage < 0, at,
            "the contract check after the reference stage " + std::to_string(refusedStage) + " failed: " + contract);
      CHECK(rc == 0, at, "frame_end returned " + std::to_string(rc) + ": " + error_text());
      report_streams(at, streams);
      check_frame(at, target);
      // (A refusal builds its message on the heap: then the count says nothing.)
      if (way == 2 && failedStage < 0 && refusedStage < 0)
        CHECK(allocations == 0, at, "a repeated identical frame made " + std::to_string(allocations) + " allocations");
      if (way == 3) same_as_kept(at, 1, lines ? 1 : std::min(threads, easel_height()));
    }
  }
  easel_set_threads(1);
}

bool apply(const Switches& s) {
  return easel_set_shading(s.shading) == 0 && easel_set_raster(s.raster) == 0 && easel_set_zbuffer(s.zbuffer) == 0 &&
         easel_set_depth(s.depth) == 0 && easel_set_cull(s.cull) == 0 && easel_set_debug(s.debug) == 0;
}

// Draws the current scene with each of `combos` switch settings at this size and camera.
void draw_all(const std::string& scene, const Place& where, int width, int height, const CameraCase& camera,
              const std::vector<int>& combos) {
  const std::string base =
      scene + " " + std::to_string(width) + "x" + std::to_string(height) + " camera=" + camera.name;
  if (easel_set_size(width, height) != 0) {
    CHECK(false, base, "set_size failed: " + error_text());
    return;
  }
  const int placed = set_camera(camera, where);
  if (placed == 0) return;
  if (placed < 0) {
    CHECK(false, base, "set_camera failed: " + error_text());
    return;
  }
  for (int i : combos) {
    const Switches s = switches(i);
    if (!apply(s)) {
      CHECK(false, base + " " + text(s), "setting the switches failed: " + error_text());
      continue;
    }
    draw(base + " " + text(s), s.shading == 0);
  }
}

// A texture for the scene: procedural, cycling names, sizes and sampler settings.
std::string use_texture(int n) {
  static const char* kNames[] = {"checker", "bricks"};
  static const int kSizes[] = {64, 1, 7, 256};
  const int filter = (n / 3) % 2, wrap = (n / 5) % 2;
  std::string what;
  if (n % 7 == 6) {
    // One from the page: 3x5 texels of anything, alpha included.
    uint8_t rgba[3 * 5 * 4];
    for (int k = 0; k < int(sizeof rgba); ++k) rgba[k] = uint8_t(k * 73 + n * 19);
    what = "rgba/3x5";
    CHECK(easel_set_texture_rgba(rgba, 3, 5) == 0, "texture " + what, error_text());
  } else {
    const char* name = kNames[n % 2];
    const int size = kSizes[(n / 2) % 4];
    what = std::string(name) + "/" + std::to_string(size);
    CHECK(easel_make_texture(name, size) == 0, "texture " + what, error_text());
  }
  what += std::string(filter ? " bilinear" : " nearest") + (wrap ? " clamp" : " repeat");
  CHECK(easel_set_sampler(filter, wrap) == 0, "sampler " + what, error_text());
  return "tex=" + what;
}

std::vector<int> all_switches() {
  std::vector<int> v(kSwitchCount);
  for (int i = 0; i < kSwitchCount; ++i) v[i] = i;
  return v;
}

// `count` switch settings picked without repeats, in a fixed pseudo-random order.
std::vector<int> some_switches(std::mt19937& rng, int count) {
  std::vector<int> v = all_switches();
  std::shuffle(v.begin(), v.end(), rng);
  v.resize(std::min(count, kSwitchCount));
  return v;
}

// ---- Generated shapes ---------------------------------------------------------

// The full-size target is slow under the sanitizers, so each scene meets only a
// few cameras there, taken in turn: over the run every camera is met several times.
int g_nextBigCamera = 0;

void draw_big(const std::string& scene, const Place& where, int cameras, std::mt19937& rng) {
  for (int k = 0; k < cameras; ++k) {
    draw_all(scene, where, 800, 600, kCameras[g_nextBigCamera], some_switches(rng, 1));
    g_nextBigCamera = (g_nextBigCamera + 1) % kCameraCount;
  }
}

// How many switch settings a hard camera gets at a tiny size. The teapot has far
// more vertices than the other shapes and costs as much more per frame.
int density(const char* shape, int tessellation) {
  if (std::strcmp(shape, "teapot") != 0) return 24;
  return tessellation <= 1 ? 12 : tessellation <= 3 ? 6 : 2;
}

const char* kShapes[] = {"tetrahedron", "cube", "cylinder", "cone", "sphere", "torus", "teapot"};
const int kTessellations[] = {1, 3, 6};

void shapes(std::mt19937& rng) {
  int textures = 0;
  for (const char* shape : kShapes)
    for (int tess : kTessellations) {
      const std::string scene = std::string(shape) + "/" + std::to_string(tess);
      g_drawing = "load_shape " + scene;
      if (easel_load_shape(shape, tess) != 0) {
        CHECK(false, scene, "load_shape failed: " + error_text());
        continue;
      }
      const Place where;
      const int n = density(shape, tess);
      // Tiny targets: every switch setting under the plain camera, and under every
      // hard camera a different share of them, so that over the shapes and the two
      // sizes each camera meets every shading, raster variant and debug view.
      for (int size = 0; size < 2; ++size) {
        const int W = size ? 7 : 1, H = size ? 3 : 1;
        const std::string tex = use_texture(textures++);
        draw_all(scene + " " + tex, where, W, H, kCameras[0],
                 size || n == 24 ? all_switches() : some_switches(rng, 10 * n));
        for (int c = 1; c < kCameraCount; ++c)
          draw_all(scene + " " + tex, where, W, H, kCameras[c], some_switches(rng, n));
      }
      const std::string textured = scene + " " + use_texture(textures++);
      draw_big(textured, where, tess == 6 ? 4 : 1, rng);
      // Extreme aspect ratios: the largest width and height the API takes, one pixel across.
      if (tess == 3)
        for (int c : {0, 1 + int(std::strlen(shape)) % (kCameraCount - 1)}) {
          draw_all(textured, where, 4096, 1, kCameras[c], some_switches(rng, 4));
          draw_all(textured, where, 1, 4096, kCameras[c], some_switches(rng, 4));
        }
    }
}

// Shapes large enough that the vertex and triangle loops of the reference stages
// split over threads (pipeline/runs.h), so that draw() compares their runs, and
// how they are closed up, with one thread.
void large_shapes(std::mt19937& rng) {
  for (const char* shape : {"sphere", "torus"}) {
    const std::string scene = std::string(shape) + "/256";
    g_drawing = "load_shape " + scene;
    if (easel_load_shape(shape, 256) != 0) {
      CHECK(false, scene, "load_shape failed: " + error_text());
      continue;
    }
    const std::string textured = scene + " " + use_texture(int(std::strlen(shape)));
    for (int c : {0, 5, 7}) draw_all(textured, Place(), 64, 48, kCameras[c], some_switches(rng, 8));
  }
}

// Shapes scaled by 1e-6 and 1e6 through the object transform, squashed flat or to
// a point, mirrored, and placed near 1e6 by the world transform; the cameras
// scaled with them, or not.
void scaled_shapes(std::mt19937& rng) {
  struct Case {
    const char* shape;
    float scale[3];
    float offset, R;  // where the cameras look: offset * (1, -0.5, 0.25), R as in Place
  } cases[] = {
      {"cube", {1e-6f, 1e-6f, 1e-6f}, 0, 1e-6f},
      {"sphere", {1e-6f, 1e-6f, 1e-6f}, 0, 1},
      {"torus", {1e6f, 1e6f, 1e6f}, 0, 1e6f},
      {"teapot", {1e6f, 1e6f, 1e6f}, 0, 1},
      {"cone", {1, 1, 1}, 1e6f, 1},
      {"teapot", {1e-3f, 1e-3f, 1e-3f}, 1e6f, 1e-3f},
      {"cylinder", {1e6f, 1e6f, 1e6f}, 1e6f, 1e6f},
      {"sphere", {1, 0, 1}, 0, 1},
      {"torus", {0, 1, 1}, 0, 1},
      {"cube", {0, 0, 0}, 0, 1},
      {"teapot", {-1, 1, 1}, 0, 1},
      {"cylinder", {1e-6f, 1, 1e6f}, 0, 1},
  };
  int textures = 5;
  for (const Case& c : cases) {
    if (easel_load_shape(c.shape, 3) != 0) {
      CHECK(false, c.shape, "load_shape failed: " + error_text());
      continue;
    }
    const float zero[3] = {0, 0, 0}, rotate[3] = {20, 30, 40};
    const float offset[3] = {c.offset, -0.5f * c.offset, 0.25f * c.offset};
    CHECK(easel_set_object_transform(0, c.scale, rotate, zero) == 0, c.shape, error_text());
    CHECK(easel_set_world_transform(0, zero, offset) == 0, c.shape, error_text());
    Place where;
    where.R = c.R;
    for (int k = 0; k < 3; ++k) where.centre[k] = offset[k];
    char name[256];
    std::snprintf(name, sizeof name, "%s/3 scale=(%g,%g,%g) rotate=(20,30,40) at=(%g,%g,%g) camera R=%g", c.shape,
                  c.scale[0], c.scale[1], c.scale[2], offset[0], offset[1], offset[2], c.R);
    const std::string scene = std::string(name) + " " + use_texture(textures++);
    for (int cam = 0; cam < kCameraCount; ++cam)
      draw_all(scene, where, 7, 3, kCameras[cam], some_switches(rng, density(c.shape, 3)));
    draw_big(scene, where, 2, rng);
  }
}

// ---- Hand-made meshes -----------------------------------------------------------

struct MeshCase {
  std::string name;
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  std::vector<float> normals, colors, uvs;  // empty: not given
  bool raw = false;                         // keep the coordinates (undo the loader's centring)
  Place where;                              // where the cameras look
};

std::vector<MeshCase> mesh_cases() {
  std::vector<MeshCase> m;
  auto add = [&](std::string name, std::vector<float> p, std::vector<uint32_t> i) -> MeshCase& {
    m.push_back(MeshCase{std::move(name), std::move(p), std::move(i), {}, {}, {}, false, {}});
    return m.back();
  };
  add("one-triangle", {-1, -1, 0, 1, -1, 0, 0, 1, 0}, {0, 1, 2});
  add("zero-area-only", {0.3f, 0.3f, 0.3f, 0.3f, 0.3f, 0.3f, 0.3f, 0.3f, 0.3f}, {0, 1, 2, 2, 1, 0});
  add("degenerate-mixed", {0, 0, 0, 1, 1, 1, 2, 2, 2, -1, 1, 0, 0.5f, 0.5f, 0.5f},
      {0, 0, 0, 0, 0, 1, 0, 1, 2, 1, 1, 2, 2, 1, 0, 0, 1, 3, 3, 3, 3, 4, 4, 0, 0, 4, 1});
  add("collinear", {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3}, {0, 1, 2, 1, 2, 3, 0, 3, 1});
  add("repeated-vertices", {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 1, 0, 0, 2, 2, 2, 2, 0, 1, 2});
  add("sliver", {0, 0, 0, 1, 0, 0, 0.5f, 1e-7f, 0, 0, 0, 0, 0, 1, 0, 1e-7f, 0.5f, 0}, {0, 1, 2, 3, 4, 5});
  add("needle", {-100, 0, 0, 100, 0, 0, 0, 1e-3f, 1e-3f, 0, -50, 0, 0, 50, 0, 1e-4f, 0, 0}, {0, 1, 2, 3, 4, 5});
  {
    // A fan of 64 hair-thin triangles around a point, each a few thousandths of a degree wide.
    std::vector<float> p = {0, 0, 0};
    std::vector<uint32_t> i;
    for (int k = 0; k < 128; ++k) {
      const float a = float(k / 2) * 0.098f + (k % 2) * 5e-5f;
      p.insert(p.end(), {std::cos(a), std::sin(a), 0.01f * float(k % 3)});
    }
    for (uint32_t k = 0; k < 64; ++k) i.insert(i.end(), {0, 1 + 2 * k, 2 + 2 * k});
    add("sliver-fan", p, i);
  }
  {
    MeshCase& c = add("one-far-off-1e7", {-1, -1, 0, 1, -1, 0, 0, 1, 0, 1e7f, -1, 0, 1e7f + 2, -1, 0, 1e7f, 1, 0},
                      {0, 1, 2, 3, 4, 5});
    c.raw = true;  // the camera beside the first, the second 1e7 off to the side
  }
  add("far-off-1e7-centred", {-1, -1, 0, 1, -1, 0, 0, 1, 0, 1e7f, -1, 0, 1e7f + 2, -1, 0, 1e7f, 1, 0},
      {0, 1, 2, 3, 4, 5});
  {
    // A small box's faces at coordinates near 1e6, the camera beside them.
    std::vector<float> p;
    const float o[3] = {1e6f, -1e6f, 1e6f};
    for (int k = 0; k < 8; ++k)
      p.insert(p.end(), {o[0] + (k & 1 ? 1 : -1), o[1] + (k & 2 ? 1 : -1), o[2] + (k & 4 ? 1 : -1)});
    MeshCase& c = add("box-at-1e6", p, {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                        2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5});
    c.raw = true;
    for (int k = 0; k < 3; ++k) c.where.centre[k] = o[k];
  }
  {
    std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    std::vector<uint32_t> i = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    std::vector<float> tiny = p, huge = p;
    for (float& x : tiny) x *= 1e-6f;
    for (float& x : huge) x *= 1e6f;
    add("tetra-1e-6", tiny, i).where.R = 1e-6f;
    add("tetra-1e6", huge, i).where.R = 1e6f;
    add("tetra-1e-6-camera-1", tiny, i);
    add("tetra-1e6-camera-1", huge, i);
  }
  {
    // A ground plane two million units wide under the eye, and a triangle through the eye.
    MeshCase& c =
        add("ground-and-eye", {-1e6f, -1, 1e6f, 1e6f, -1, 1e6f, 0, -1, -1e6f, 0, 0, 3, 1, 0, -1, -1, 0.5f, -1},
            {0, 1, 2, 3, 4, 5});
    c.raw = true;
  }
  {
    // Every attribute given, at its edges: zero normals, colours 0 and 1, uvs far from 0.
    MeshCase& c =
        add("attributes", {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, 0, 0, 0.5f}, {0, 1, 2, 0, 2, 3, 0, 1, 4, 2, 3, 4});
    c.normals = {0, 0, 1, 0, 0, -1, 0, 0, 0, 1e-20f, 0, 0, 0.6f, 0.8f, 0};
    c.colors = {0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0.5f, 0.5f, 1};
    c.uvs = {-1e4f, 3e4f, 1e4f + 0.5f, -7, 1e-30f, 0, 0.999999f, 1, -0.5f, 2};
  }
  {
    MeshCase& c = add("uv-degenerate", {-1, -1, 0, 1, -1, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 2, 0, 3, 1, 1, 3, 2});
    c.uvs = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};  // no gradient: tangents have nothing to go by
  }
  {
    // Texture coordinates near the ends of the float range, and far apart.
    // The largest texture coordinates a mesh may bring (larger are refused, below).
    MeshCase& c = add("uv-extreme", {-1, -1, 0, 1, -1, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0});
    c.uvs = {1e6f, -1e6f, -1e6f, 1e6f, 999999.9f, 0, 0.5f, -1e6f};
  }
  {
    // A vertex exactly where the point light is (world (3, 1, 4)).
    MeshCase& c = add("vertex-at-light", {3, 1, 4, 2, 0, 3, 2, 1.5f, 3, -1, -1, 0, 1, -1, 0, 0, 1, 0},
                      {0, 1, 2, 3, 4, 5, 0, 2, 1});
    c.raw = true;
  }
  {
    // Triangle soup: corners in every direction, from a thousandth to 10^4 away.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1, 1), exponent(-3, 4);
    std::vector<float> p;
    std::vector<uint32_t> i;
    for (int k = 0; k < 3 * 400; ++k) {
      float d[3] = {unit(rng), unit(rng), unit(rng)};
      const float r = std::pow(10.0f, exponent(rng)) / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + 1e-12f);
      p.insert(p.end(), {d[0] * r, d[1] * r, d[2] * r});
      i.push_back(uint32_t(k % 7 == 3 ? k / 2 : k));  // some corners shared, some triangles fold back
    }
    MeshCase& c = add("soup", p, i);
    c.raw = true;
  }
  return m;
}

// Meshes are a few triangles: every switch setting under the plain camera, and 30
// under each hard one, at a tiny size; fewer at 64x48 and at full size.
void meshes(std::mt19937& rng) {
  int textures = 3;
  for (const MeshCase& c : mesh_cases()) {
    const uint32_t V = uint32_t(c.positions.size() / 3), T = uint32_t(c.indices.size() / 3);
    g_drawing = "load_mesh " + c.name;
    int rc = easel_load_mesh(c.positions.data(), V, c.indices.data(), T, c.normals.empty() ? nullptr : c.normals.data(),
                             c.colors.empty() ? nullptr : c.colors.data(), c.uvs.empty() ? nullptr : c.uvs.data());
    if (rc != 0) {
      CHECK(false, "mesh " + c.name, "load_mesh failed: " + error_text());
      continue;
    }
    if (c.raw) {
      const float one[3] = {1, 1, 1}, zero[3] = {0, 0, 0};
      CHECK(easel_set_object_transform(0, one, zero, zero) == 0, "mesh " + c.name, error_text());
    }
    const std::string scene = "mesh " + c.name + " " + use_texture(textures++);
    for (int cam = 0; cam < kCameraCount; ++cam) {
      draw_all(scene, c.where, 7, 3, kCameras[cam], cam == 0 ? all_switches() : some_switches(rng, 30));
      draw_all(scene, c.where, 64, 48, kCameras[cam], some_switches(rng, 6));
    }
    draw_big(scene, c.where, 2, rng);
  }
  // Several objects showing one mesh, each with its own transforms.
  if (easel_load_shape("torus", 6) == 0) {
    for (int k = 0; k < 3; ++k) CHECK(easel_add_object() == k + 1, "add_object", error_text());
    for (uint32_t k = 0; k < 4; ++k) {
      const float scale[3] = {1, 0.5f + k, 1}, rotate[3] = {10.0f * k, 0, 90}, translate[3] = {0, 0, -1.5f * k};
      const float wr[3] = {0, 45.0f * k, 0}, wt[3] = {0.7f * k, 0, 0};
      CHECK(easel_set_object_transform(k, scale, rotate, translate) == 0, "object transform", error_text());
      CHECK(easel_set_world_transform(k, wr, wt) == 0, "world transform", error_text());
    }
    const Place where;
    const std::string scene = "torus/6 x4 objects " + use_texture(textures++);
    for (int cam = 0; cam < kCameraCount; ++cam) draw_all(scene, where, 7, 3, kCameras[cam], some_switches(rng, 12));
    draw_big(scene, where, 3, rng);
  }
}

// ---- Lights and materials ---------------------------------------------------------

// Lights where they are hardest: a point light at the eye, one inside the object,
// one at a vertex; none at all; and the material at the ends of its ranges.
void lights(std::mt19937& rng) {
  struct Case {
    const char* name;
    int count;
    float lights[4 * 7];
    float albedo[3], ambient, diffuse, specular, shininess;
  } cases[] = {
      {"four: point at the eye, point inside, point at a vertex, directional",
       4,
       {1, 0, 0, 3, 1, 1, 1, 1, 0, 0.5f, 0.2f, 0.5f, 0.2f, 0.1f, 1, 1, 1, 1, 1, 1, 1, 0, -1, -1, -1, 0, 0, 0},
       {1, 1, 1},
       1,
       1,
       1,
       4096},
      {"none", 0, {}, {0, 0, 0}, 0, 0, 0, 1},
      {"one directional, tiny direction, bright, shininess 1",
       1,
       {0, 0, 1e-18f, 0, 10, 10, 10},
       {0.5f, 0.5f, 0.5f},
       0,
       1,
       1,
       1},
  };
  int textures = 11;
  for (const Case& c : cases) {
    g_drawing = std::string("lights ") + c.name;
    CHECK(easel_load_shape("cube", 3) == 0, g_drawing, error_text());  // corners at (+-1, +-1, +-1)
    CHECK(easel_set_lights(c.count ? c.lights : nullptr, c.count) == 0, g_drawing, "set_lights: " + error_text());
    CHECK(easel_set_material(c.albedo, c.ambient, c.diffuse, c.specular, c.shininess) == 0, g_drawing,
          "set_material: " + error_text());
    const std::string scene = std::string("cube/3 lights=") + c.name + " " + use_texture(textures++);
    const Place where;
    for (int cam = 0; cam < kCameraCount; ++cam) draw_all(scene, where, 7, 3, kCameras[cam], some_switches(rng, 24));
    draw_big(scene, where, 2, rng);
  }
}

// ---- Bad input ------------------------------------------------------------------

// Sets a known message (allowed in the middle of a frame too), so that a refusal
// that leaves the previous message in place is caught.
constexpr const char* kSentinel = "max_bytes 4294967295";
void sentinel() { easel_gunzip(nullptr, 0, 0xffffffffu); }

void refused(const std::string& what, int rc) {
  const std::string e = error_text();
  CHECK(rc == -1, "bad input: " + what, "returned " + std::to_string(rc) + ", not -1");
  CHECK(!e.empty() && e.find(kSentinel) == std::string::npos, "bad input: " + what,
        "easel_last_error() is " + (e.empty() ? std::string("empty") : "still the previous message '" + e + "'"));
}

// The same for a call that returns a pointer: null, and a message.
void refused_null(const std::string& what, const void* p) {
  const std::string e = error_text();
  CHECK(p == nullptr, "bad input: " + what, "returned a pointer, not null");
  CHECK(!e.empty() && e.find(kSentinel) == std::string::npos, "bad input: " + what,
        "easel_last_error() is " + (e.empty() ? std::string("empty") : "still the previous message '" + e + "'"));
}

#define REFUSED(call)     \
  do {                    \
    sentinel();           \
    refused(#call, call); \
  } while (0)

void bad_input() {
  g_drawing = "bad input";
  const float nan = std::nanf(""), inf = INFINITY;
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint32_t idx[3] = {0, 1, 2};
  // A good mesh first: a refused load must leave it in place.
  CHECK(easel_load_mesh(tri, 3, idx, 1, nullptr, nullptr, nullptr) == 0, "bad input: setup", error_text());

  float p[9];
  for (int k = 0; k < 9; ++k) {
    std::memcpy(p, tri, sizeof p);
    p[k] = k % 2 ? nan : -inf;
    REFUSED(easel_load_mesh(p, 3, idx, 1, nullptr, nullptr, nullptr));
  }
  const uint32_t past[3] = {0, 1, 3}, huge[3] = {0xffffffffu, 0, 1};
  REFUSED(easel_load_mesh(tri, 3, past, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 3, huge, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 2, idx, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 0, idx, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 3, idx, 0, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(nullptr, 3, idx, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 3, nullptr, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 0xffffffffu, idx, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 3, idx, 0xffffffffu, nullptr, nullptr, nullptr));
  const float badNormals[9] = {0, 0, 1, 0, 0, 1, 0, nan, 1};
  const float badColors[9] = {0, 0, 0, 1, 1, 1, 0.5f, 1.5f, 0};
  const float nanColors[9] = {0, 0, 0, 1, 1, 1, 0.5f, nan, 0};
  const float badUvs[6] = {0, 0, 1, inf, 0, 1};
  const float hugeUvs[6] = {0, 0, 3e38f, 0, 0, 1};
  REFUSED(easel_load_mesh(tri, 3, idx, 1, nullptr, nullptr, hugeUvs));
  REFUSED(easel_load_mesh(tri, 3, idx, 1, badNormals, nullptr, nullptr));
  REFUSED(easel_load_mesh(tri, 3, idx, 1, nullptr, badColors, nullptr));
  REFUSED(easel_load_mesh(tri, 3, idx, 1, nullptr, nanColors, nullptr));
  REFUSED(easel_load_mesh(tri, 3, idx, 1, nullptr, nullptr, badUvs));
  CHECK(easel_mesh_vertex_count() == 3 && easel_mesh_triangle_count() == 1, "bad input: refused meshes",
        "the scene changed: " + std::to_string(easel_mesh_vertex_count()) + " vertices");

  for (int v : {-1, 6, 1000, INT32_MIN}) REFUSED(easel_set_shading(v));
  for (int v : {-1, 2, 7}) REFUSED(easel_set_raster(v));
  for (int v : {-1, 5, 99}) REFUSED(easel_set_debug(v));
  for (int v : {-1, 2, 255}) REFUSED(easel_set_zbuffer(v));
  for (int v : {-1, int(EASEL_DEPTH_COUNT), 255}) REFUSED(easel_set_depth(v));
  for (int v : {-1, 2, 255}) REFUSED(easel_set_cull(v));
  for (int v : {-1, 2}) REFUSED(easel_set_sampler(v, 0));
  for (int v : {-1, 2}) REFUSED(easel_set_sampler(0, v));

  for (auto wh :
       {std::pair<int, int>{0, 0}, {0, 10}, {10, 0}, {5000, 5000}, {5000, 10}, {10, 5000}, {-1, 5}, {4097, 1}})
    REFUSED(easel_set_size(wh.first, wh.second));

  const float eye[3] = {0, 0, 3}, target[3] = {0, 0, 0}, up[3] = {0, 1, 0};
  const float along[3] = {0, 0, -2}, zero[3] = {0, 0, 0}, nanv[3] = {0, nan, 0}, infv[3] = {inf, 0, 0};
  REFUSED(easel_set_camera(eye, eye, up, 45, 0, 0, 0, 0));        // eye == target
  REFUSED(easel_set_camera(eye, target, along, 45, 0, 0, 0, 0));  // up parallel
  REFUSED(easel_set_camera(eye, target, eye, 45, 0, 0, 0, 0));    // up parallel, the other way
  REFUSED(easel_set_camera(eye, target, zero, 45, 0, 0, 0, 0));   // up zero
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 10, 1, 0));    // near > far
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 2, 2, 0));     // near == far
  REFUSED(easel_set_camera(eye, target, up, 45, 0, -1, 10, 0));   // near < 0
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 0, 10, 0));    // near 0 with a far
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 1, inf, 0));
  REFUSED(easel_set_camera(eye, target, up, 45, 0, nan, 10, 0));
  REFUSED(easel_set_camera(eye, target, up, 0, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, target, up, 180, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, target, up, -5, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, target, up, nan, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, target, up, 45, -1, 0, 0, 1));
  REFUSED(easel_set_camera(eye, target, up, 45, nan, 0, 0, 1));
  REFUSED(easel_set_camera(eye, target, up, 45, inf, 0, 0, 1));
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 0, 0, 2));
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 0, 0, -1));
  REFUSED(easel_set_camera(nanv, target, up, 45, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, infv, up, 45, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, target, nanv, 45, 0, 0, 0, 0));
  REFUSED(easel_set_camera(nullptr, target, up, 45, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, nullptr, up, 45, 0, 0, 0, 0));
  REFUSED(easel_set_camera(eye, target, nullptr, 45, 0, 0, 0, 0));

  const float light[7] = {1, 0, 2, 0, 1, 1, 1}, white[3] = {1, 1, 1};
  float bad[7];
  REFUSED(easel_set_lights(light, 5));
  REFUSED(easel_set_lights(light, -1));
  for (int k = 0; k < 7; ++k) {
    std::memcpy(bad, light, sizeof bad);
    bad[k] = nan;
    REFUSED(easel_set_lights(bad, 1));
  }
  for (float kindValue : {2.0f, 0.5f, -1.0f}) {
    std::memcpy(bad, light, sizeof bad);
    bad[0] = kindValue;
    REFUSED(easel_set_lights(bad, 1));
  }
  const float zeroDirection[7] = {0, 0, 0, 0, 1, 1, 1}, negative[7] = {1, 0, 0, 0, 1, -0.5f, 1};
  REFUSED(easel_set_lights(zeroDirection, 1));
  REFUSED(easel_set_lights(negative, 1));
  const float albedoHigh[3] = {1.5f, 0, 0}, albedoNan[3] = {0, nan, 0}, albedoLow[3] = {0, 0, -0.1f};
  REFUSED(easel_set_material(nullptr, 0.1f, 0.8f, 0.3f, 32));
  REFUSED(easel_set_material(albedoHigh, 0.1f, 0.8f, 0.3f, 32));
  REFUSED(easel_set_material(albedoNan, 0.1f, 0.8f, 0.3f, 32));
  REFUSED(easel_set_material(albedoLow, 0.1f, 0.8f, 0.3f, 32));
  REFUSED(easel_set_material(white, -0.1f, 0.8f, 0.3f, 32));
  REFUSED(easel_set_material(white, 0.1f, 1.1f, 0.3f, 32));
  REFUSED(easel_set_material(white, 0.1f, 0.8f, nan, 32));
  REFUSED(easel_set_material(white, 0.1f, 0.8f, 0.3f, 0.5f));
  REFUSED(easel_set_material(white, 0.1f, 0.8f, 0.3f, 5000));
  REFUSED(easel_set_material(white, 0.1f, 0.8f, 0.3f, nan));
  REFUSED(easel_set_material(white, 0.1f, 0.8f, 0.3f, inf));

  REFUSED(easel_load_shape("no-such-shape", 3));
  REFUSED(easel_load_shape(nullptr, 3));
  REFUSED(easel_load_shape("cube", -1));
  REFUSED(easel_load_shape("cube", 257));
  REFUSED(easel_make_texture("checker", 0));
  REFUSED(easel_make_texture("checker", 5000));
  REFUSED(easel_make_texture(nullptr, 8));
  const uint8_t rgba[16] = {};
  REFUSED(easel_set_texture_rgba(nullptr, 2, 2));
  REFUSED(easel_set_texture_rgba(rgba, 0, 2));
  REFUSED(easel_set_texture_rgba(rgba, 2, -1));

  const float one[3] = {1, 1, 1};
  REFUSED(easel_set_object_transform(7, one, zero, zero));
  REFUSED(easel_set_object_transform(0, nanv, zero, zero));
  REFUSED(easel_set_object_transform(0, one, infv, zero));
  REFUSED(easel_set_object_transform(0, one, zero, nullptr));
  REFUSED(easel_set_world_transform(7, zero, zero));
  REFUSED(easel_set_world_transform(0, nanv, zero));
  REFUSED(easel_set_world_transform(0, zero, infv));

  // Models: malformed files are refused whole, the scene left as it was.
  const char* files[] = {
      "",
      "v 1 2\nf 1 2 3\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n",
      "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
      "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/0 2/1 3/1\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n",
  };
  for (const char* f : files) {
    const std::string what = std::string("easel_load_model(\"") + std::string(f).substr(0, 40) + "...\")";
    sentinel();
    const uint8_t* bytes = reinterpret_cast<const uint8_t*>(f);
    refused(what, easel_load_model(*f ? bytes : reinterpret_cast<const uint8_t*>("x"), uint32_t(std::strlen(f))));
  }
  const uint8_t notGzip[] = {0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3, 0xff, 0xff, 0xff, 0xff};
  REFUSED(easel_load_model(notGzip, sizeof notGzip));
  REFUSED(easel_load_model(nullptr, 10));
  REFUSED(easel_gunzip(notGzip, sizeof notGzip, 0));
  REFUSED(easel_gunzip(notGzip, 2, 0));
  REFUSED(easel_gunzip(nullptr, 4, 0));
  CHECK(easel_mesh_vertex_count() == 3 && easel_mesh_triangle_count() == 1, "bad input: refused models",
        "the scene changed: " + std::to_string(easel_mesh_vertex_count()) + " vertices");

  // Frames out of order, and options changed in the middle of one.
  REFUSED(easel_run_stage(0));
  REFUSED(easel_frame_end());
  REFUSED(easel_check_stage(0));
  sentinel();
  refused_null("easel_frame_stream_resize(0, 3) outside a frame", easel_frame_stream_resize(0, 3));
  REFUSED(easel_frame_begin(2));
  REFUSED(easel_frame_begin(-1));
  CHECK(easel_frame_begin(0) == 0, "bad input: frame_begin", error_text());
  REFUSED(easel_frame_begin(0));
  REFUSED(easel_run_stage(EASEL_STAGE_COUNT));
  REFUSED(easel_run_stage(-1));
  REFUSED(easel_check_stage(EASEL_STAGE_COUNT));
  REFUSED(easel_check_stage(-1));
  for (auto r : {std::pair<int, uint32_t>{99, 3}, {-1, 3}, {12, 3}, {14, 0}, {0, 0xffffffffu}}) {
    sentinel();
    refused_null("easel_frame_stream_resize(" + std::to_string(r.first) + ", " + std::to_string(r.second) + ")",
                 easel_frame_stream_resize(r.first, r.second));
  }
  REFUSED(easel_set_lights(light, 1));
  REFUSED(easel_set_material(white, 0.1f, 0.8f, 0.3f, 32));
  CHECK(easel_run_stage(0) == 0 && easel_run_stage(2) == 0, "bad input: run_stage", error_text());
  REFUSED(easel_run_stage(1));
  REFUSED(easel_run_stage(2));
  REFUSED(easel_set_size(10, 10));
  REFUSED(easel_set_shading(1));
  REFUSED(easel_set_camera(eye, target, up, 45, 0, 0, 0, 0));
  REFUSED(easel_load_shape("cube", 1));
  REFUSED(easel_load_mesh(tri, 3, idx, 1, nullptr, nullptr, nullptr));
  REFUSED(easel_make_texture("checker", 8));
  REFUSED(easel_add_object());
  REFUSED(easel_render(0));
  CHECK(easel_run_stage(4) == 0 && easel_frame_end() == 0, "bad input: finishing the frame", error_text());

  // After all that, a frame is still drawn as usual.
  CHECK(easel_set_size(31, 17) == 0 && easel_set_shading(3) == 0 &&
            easel_set_camera(eye, target, up, 45, 0, 0, 0, 0) == 0,
        "bad input: recovery", error_text());
  draw("bad input: recovery frame", false);

  // Streams the frame does not need (normals and tangents, flat), grown by the page
  // before the first stage: that stage transforms what the list holds, no more.
  CHECK(easel_set_shading(EASEL_SHADING_FLAT) == 0, "bad input: flat", error_text());
  for (const bool onePass : {false, true}) {
    g_drawing =
        std::string("bad input: unneeded streams grown before ") + (onePass ? "the one pass" : "the object stage");
    CHECK(easel_frame_begin(0) == 0, g_drawing, error_text());
    for (int id : {EASEL_STREAM_NORMAL, EASEL_STREAM_TANGENT})
      CHECK(easel_frame_stream_resize(id, 3 * easel_mesh_vertex_count()) != nullptr, g_drawing, error_text());
    CHECK((onePass ? easel_run_model_view() : easel_run_stage(EASEL_STAGE_OBJECT)) == 0 && easel_frame_end() == 0,
          g_drawing, error_text());
  }

  // Last, as a crash here ends the run: null data with a count.
  g_drawing = "bad input: easel_set_lights(nullptr, 1)";
  REFUSED(easel_set_lights(nullptr, 1));
}

}  // namespace

// When AddressSanitizer ends the run, the failures so far are summed up still.
void on_sanitizer_death() {
  print_kinds();
  std::printf("FAILED: %ld checks, %ld failed, %ld frames; stopped by a sanitizer while drawing: %s\n", g_checks,
              g_failures, g_frames, g_drawing.c_str());
  std::fflush(stdout);
}

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  __sanitizer_set_death_callback(on_sanitizer_death);
  if (const char* all = std::getenv("EASEL_CHECK_PRINT_ALL")) g_printAll = *all && *all != '0';
  const auto start = std::chrono::steady_clock::now();
  std::mt19937 rng(20240611);
  auto phase = [&](const char* name, auto&& run) {
    const auto t0 = std::chrono::steady_clock::now();
    const long frames = g_frames, failures = g_failures;
    run();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%-14s %7ld frames  %5ld failed checks  %6.1f s\n", name, g_frames - frames, g_failures - failures, s);
    std::fflush(stdout);
  };
  phase("shapes", [&] { shapes(rng); });
  phase("large shapes", [&] { large_shapes(rng); });
  phase("scaled shapes", [&] { scaled_shapes(rng); });
  phase("meshes", [&] { meshes(rng); });
  phase("lights", [&] { lights(rng); });
  phase("bad input", [] { bad_input(); });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_kinds();
  std::printf("%s: %ld checks, %ld failed, %ld frames, %ld camera placements skipped, %.1f s\n",
              g_failures ? "FAILED" : "OK", g_checks, g_failures, g_frames, g_skipped, s);
  return g_failures ? 1 : 0;
}
