// Fuzz target: the contract check (pipeline/contract.cpp), which guards the
// stages after one that the page ran in place of the reference. The input picks a
// scene, options and a stage; the frame runs up to that stage, then its streams are
// overwritten as a student's stage might leave them (NaN, infinities, huge values,
// indices out of range, streams cut short or grown), and the check judges it.
//   - When it refuses, the message names the stage and the first bad element: the
//     element is bad, and none before it in the order the check reads them is;
//     or it names a length that is wrong, and the length is the stream's.
//   - When it accepts, the rest of the frame runs on the reference stages, which
//     must not fail (the sanitizers watch them).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz.h"
#include "pipeline/contract.h"
#include "pipeline/pipeline.h"
#include "pipeline/raster/raster.h"
#include "scene/shapes.h"
#include "scene/textures.h"
#include "values.h"

namespace {

using easel::Frame;
using easel::kStageNames;
using easel::Stage;
using easel::Stream;

const char* const kShapes[] = {"tetrahedron", "cube", "cylinder", "cone", "sphere", "torus"};

// ---- The frame as the input sets it up ----------------------------------------

void set_scene(FuzzedDataProvider& in, easel::Pipeline& p) {
  easel::make_texture("checker", 8, p.scene.texture);  // for textured and bump shading
  p.scene.heightMap = easel::height_from_luminance(p.scene.texture);
  easel::Mesh mesh;
  easel::make_shape(in.PickValueInArray(kShapes), in.ConsumeIntegralInRange(3, 8), mesh);
  p.scene.setSingle(std::move(mesh));
  easel::Options& o = p.options;
  o = easel::Options{};
  o.width = in.ConsumeIntegralInRange(1, 40);
  o.height = in.ConsumeIntegralInRange(1, 30);
  o.shading = easel::Shading(in.ConsumeIntegralInRange(0, 5));
  o.raster = easel::RasterVariant(in.ConsumeIntegralInRange(0, 1));
  o.debug = easel::Debug(in.ConsumeIntegralInRange(0, 4));
  o.zbuffer = in.ConsumeBool();
  o.cull = in.ConsumeBool();
  o.camera.projection = easel::Projection(in.ConsumeIntegralInRange(0, 1));
}

// ---- What a student's stage may leave -----------------------------------------

// Around `limit`, the first value out of range, or anywhere.
uint32_t any_index(FuzzedDataProvider& in, uint32_t limit) {
  const uint32_t kNear[] = {limit - 1, limit, limit + 1, 0, UINT32_MAX};
  if (in.ConsumeBool()) return in.PickValueInArray(kNear);
  return in.ConsumeIntegral<uint32_t>();
}

// Around the guard band's edge, in 1/256 pixel, or anywhere.
int32_t any_fixed(FuzzedDataProvider& in) {
  const int32_t g = easel::kGuardBandPixels * easel::kSubpixel;
  const int32_t kNear[] = {g - 1, g, -(g - 1), -g, INT32_MIN, INT32_MAX, 0};
  if (in.ConsumeBool()) return in.PickValueInArray(kNear);
  return in.ConsumeIntegral<int32_t>();
}

// One element set, or (one time in eight) the stream resized. A resized stream
// holds just its new length of memory, so that a stage reading past its end reads
// past the allocation, where AddressSanitizer sees it.
template <class T, class Value>
void edit(FuzzedDataProvider& in, Stream<T>& s, Value value) {
  if (in.ConsumeIntegralInRange(0, 7) == 0) {
    s.resize(in.ConsumeIntegralInRange<size_t>(0, s.size() + 8));
    s.shrink_to_fit();
    return;
  }
  if (!s.empty()) s[in.ConsumeIntegralInRange<size_t>(0, s.size() - 1)] = value(in);
}

void edit_frame(FuzzedDataProvider& in, Frame& f) {
  const uint32_t T = f.list->triangleCount();
  const uint32_t N = uint32_t(f.screenZ.size());
  auto real = [](FuzzedDataProvider& d) { return fuzz::any_float(d); };
  auto triangle = [T](FuzzedDataProvider& d) { return any_index(d, T); };
  auto vertex = [N](FuzzedDataProvider& d) { return any_index(d, N); };
  auto fixed = [](FuzzedDataProvider& d) { return any_fixed(d); };
  for (int edits = in.ConsumeIntegralInRange(0, 12); edits > 0; --edits) {
    switch (in.ConsumeIntegralInRange(0, 12)) {
      case 0: edit(in, f.position, real); break;
      case 1: edit(in, f.normal, real); break;
      case 2: edit(in, f.color, real); break;
      case 3: edit(in, f.uv, real); break;
      case 4: edit(in, f.tangent, real); break;
      case 5: edit(in, f.faceColor, real); break;
      case 6: edit(in, f.visible, triangle); break;
      case 7: edit(in, f.screenXY, fixed); break;
      case 8: edit(in, f.screenZ, real); break;
      case 9: edit(in, f.screenInvW, real); break;
      case 10: edit(in, f.drawTris, vertex); break;
      case 11: edit(in, f.drawIds, triangle); break;
      default:  // the raster stage's depth buffer, whose size is the frame's
        if (f.target.depth) {
          const size_t pixels = size_t(f.target.width) * f.target.height;
          f.target.depth[in.ConsumeIntegralInRange<size_t>(0, pixels - 1)] = fuzz::any_float(in);
        }
    }
  }
}

// ---- The message against the frame --------------------------------------------

// The element the check reads first that breaks its stream's rule, or -1.
template <class T, class Bad>
long first_bad(const T* s, size_t n, Bad bad) {
  for (size_t i = 0; i < n; ++i)
    if (bad(s[i])) return long(i);
  return -1;
}

bool not_finite(float v) { return !std::isfinite(v); }

// The screen stage's output is read in draw order: for each vertex a drawn
// triangle names, x, y, depth, then 1/w. Returns the stream and element of the
// first that is out of range (the vertex numbers themselves are in range here).
std::string first_bad_screen_vertex(const Frame& f) {
  const int64_t limit = int64_t(easel::kGuardBandPixels) * easel::kSubpixel;
  for (const uint32_t v : f.drawTris) {
    for (int k = 0; k < 2; ++k)
      if (std::llabs(int64_t(f.screenXY[2 * v + k])) >= limit) return "screenXY[" + std::to_string(2 * v + k) + "]";
    if (!(f.screenZ[v] >= 0 && f.screenZ[v] <= 1)) return "screenZ[" + std::to_string(v) + "]";
    if (!(f.screenInvW[v] > 0 && std::isfinite(f.screenInvW[v]))) return "screenInvW[" + std::to_string(v) + "]";
  }
  return "";
}

// Face colours are read for the visible triangles only, in draw order (a culled
// triangle's may hold anything).
std::string first_bad_face_color(const Frame& f) {
  for (const uint32_t t : f.visible)
    for (size_t i = 3 * size_t(t); i < 3 * size_t(t) + 3; ++i)
      if (!std::isfinite(f.faceColor[i])) return "faceColor[" + std::to_string(i) + "]";
  return "";
}

// What the first bad element of stream `name` is, by the stream's own rule.
std::string first_bad_element(const Frame& f, const std::string& name) {
  const uint32_t T = f.list->triangleCount();
  const auto at = [&](long i) { return i < 0 ? std::string() : name + "[" + std::to_string(i) + "]"; };
  const auto past = [](uint32_t limit) { return [limit](uint32_t v) { return v >= limit; }; };
  const auto real = [&](const Stream<float>& s) { return at(first_bad(s.data(), s.size(), not_finite)); };
  if (name == "position") return real(f.position);
  if (name == "normal") return real(f.normal);
  if (name == "color") return real(f.color);
  if (name == "faceColor") return first_bad_face_color(f);
  if (name == "visible") return at(first_bad(f.visible.data(), f.visible.size(), past(T)));
  if (name == "drawIds") return at(first_bad(f.drawIds.data(), f.drawIds.size(), past(T)));
  if (name == "drawTris") return at(first_bad(f.drawTris.data(), f.drawTris.size(), past(uint32_t(f.screenZ.size()))));
  if (name == "screenXY" || name == "screenZ" || name == "screenInvW") return first_bad_screen_vertex(f);
  if (name == "depth" && f.target.depth) {
    const size_t pixels = size_t(f.target.width) * f.target.height;
    return at(first_bad(f.target.depth, pixels, [](float d) { return !(d >= 0 && d <= 1); }));
  }
  return "";
}

size_t stream_size(const Frame& f, const std::string& name) {
  if (name == "position") return f.position.size();
  if (name == "normal") return f.normal.size();
  if (name == "color") return f.color.size();
  if (name == "faceColor") return f.faceColor.size();
  if (name == "uv") return f.uv.size();
  if (name == "tangent") return f.tangent.size();
  if (name == "screenXY") return f.screenXY.size();
  if (name == "screenZ") return f.screenZ.size();
  if (name == "screenInvW") return f.screenInvW.size();
  return SIZE_MAX;
}

// A refusal names an element ("position[16] is NaN ...") or a length ("normal has
// 9 values; expected 12 ...", "drawTris has 7 entries; expected 3 per drawId (6)",
// "visible has 13 entries, more than the 12 triangles").
void require_true_message(const Frame& f, Stage stage, const std::string& message) {
  const std::string prefix = std::string("after the ") + kStageNames[int(stage)] + " stage: ";
  FUZZ_REQUIRE(message.compare(0, prefix.size(), prefix) == 0, "the message does not name the stage: " + message);
  const char* what = message.c_str() + prefix.size();
  char name[32];
  size_t i = 0, n = 0, m = 0;
  if (std::sscanf(what, "%31[A-Za-z][%zu]", name, &i) == 2) {
    const std::string named = std::string(name) + "[" + std::to_string(i) + "]";
    const std::string first = first_bad_element(f, name);
    FUZZ_REQUIRE(named == first, "the message names " + named + ", the first bad element is " +
                                     (first.empty() ? "none" : first) + ": " + message);
  } else if (std::sscanf(what, "drawTris has %zu entries; expected 3 per drawId (%zu)", &n, &m) == 2) {
    FUZZ_REQUIRE(n == f.drawTris.size() && m == 3 * f.drawIds.size() && n != m, "a wrong length: " + message);
  } else if (std::sscanf(what, "visible has %zu entries, more than the %zu", &n, &m) == 2) {
    FUZZ_REQUIRE(n == f.visible.size() && m == f.list->triangleCount() && n > m, "a wrong length: " + message);
  } else if (std::sscanf(what, "%31[A-Za-z] has %zu values; expected %zu", name, &n, &m) == 3) {
    FUZZ_REQUIRE(n == stream_size(f, name) && n != m, "a wrong length: " + message);
  } else {
    FUZZ_REQUIRE(false, "the message names no element and no length: " + message);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  easel::Pipeline p;  // a fresh one: nothing carries over from the input before
  set_scene(in, p);
  // A frame drawn whole first: what a stage that writes nothing leaves in the
  // streams is the frame before's output, as on the page.
  p.beginFrame(0);
  for (int s = 0; s < easel::kStageCount; ++s) p.runStage(Stage(s));
  p.endFrame();
  const int stage = in.ConsumeIntegralInRange(0, easel::kStageCount - 1);
  const bool reference_first = in.ConsumeBool();  // the student's stage starts from the reference's output
  p.beginFrame(0);
  for (int s = 0; s < stage + reference_first; ++s) p.runStage(Stage(s));
  Frame& f = p.frame();
  edit_frame(in, f);
  std::string message;
  if (easel::check_after_stage(f, Stage(stage), message)) {
    for (int s = stage + 1; s < easel::kStageCount; ++s) p.runStage(Stage(s));
  } else {
    require_true_message(f, Stage(stage), message);
  }
  p.endFrame();
  return 0;
}
