#include "pipeline/contract.h"

#include <cmath>

#include "pipeline/raster/raster.h"
#include "scene/scene.h"

namespace easel {

namespace {

// Collects the first failure, prefixed with the stage it followed.
struct Report {
  std::string& message;
  const char* stage;
  bool fail(const std::string& what) {
    message = std::string("after the ") + stage + " stage: " + what;
    return false;
  }
};

std::string element(const char* stream, size_t i) { return std::string(stream) + "[" + std::to_string(i) + "]"; }

// Element i of a stream of three values per `per` (vertex, triangle), named by
// `parts` ("xyz", "rgb"), is not a finite number.
bool not_finite(Report& r, const char* name, size_t i, float value, const char* per, const char* parts) {
  return r.fail(element(name, i) + " is " + (std::isnan(value) ? "NaN" : "infinite") + " (" + per + " " +
                std::to_string(i / 3) + ", " + parts[i % 3] + "); every value must be a finite number");
}

bool finite_stream(Report& r, const char* name, const Stream<float>& s, const char* parts) {
  for (size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s[i])) return not_finite(r, name, i, s[i], "vertex", parts);
  return true;
}

// A stream the frame needs must be whole; one it can go without may be left empty.
bool stream_length(Report& r, const char* name, size_t have, size_t want, const char* per, bool needed) {
  if (have == want || (have == 0 && !needed)) return true;
  return r.fail(std::string(name) + " has " + std::to_string(have) + " values; expected " + std::to_string(want) +
                " (" + per + ")");
}

// Every stream the later stages index, whichever stage wrote it, has its values
// for each of the n vertices (face colours: for each list triangle); one the frame
// can go without may be empty (the raster stage fills in missing normals, colours
// and tangents). Colours are needed where the pipeline filled them: per-vertex
// lighting writes them in place, and flat shading reads the model's own.
bool stream_lengths(Report& r, const Frame& f, size_t n) {
  const bool flat = f.options->shading == Shading::Flat;
  const bool colors = (f.streams & kColor) && (!flat || f.list->hasColors());
  const size_t T = f.list->triangleCount();
  return stream_length(r, "position", f.position.size(), 3 * n, "3 per vertex", true) &&
         stream_length(r, "normal", f.normal.size(), 3 * n, "3 per vertex", f.streams & kNormal) &&
         stream_length(r, "color", f.color.size(), 3 * n, "3 per vertex", colors) &&
         stream_length(r, "uv", f.uv.size(), 2 * n, "2 per vertex", f.streams & kUV) &&
         stream_length(r, "tangent", f.tangent.size(), 3 * n, "3 per vertex", false) &&
         stream_length(r, "faceColor", f.faceColor.size(), 3 * T, "3 per triangle", flat);
}

// The values a stage writes: positions and normals from the object and world
// stages, and the view stage's colours too. Values a stage does not write are not
// its to answer for.
bool vertex_streams(Report& r, const Frame& f, uint32_t V, bool colors) {
  return stream_lengths(r, f, V) && finite_stream(r, "position", f.position, "xyz") &&
         finite_stream(r, "normal", f.normal, "xyz") && (!colors || finite_stream(r, "color", f.color, "rgb"));
}

// "1 vertex", "812 vertices".
std::string count(uint32_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

bool index_range(Report& r, const char* name, const Stream<uint32_t>& s, uint32_t limit, const char* what,
                 const char* whats) {
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] >= limit)
      return r.fail(element(name, i) + " = " + std::to_string(s[i]) + " is past the last " + what + " (the frame has " +
                    count(limit, what, whats) + ")");
  return true;
}

// Face colours of the visible triangles, in draw order: the raster stage reads no
// other, and a culled triangle's may hold anything (a frame lights only the visible).
bool face_colors(Report& r, const Frame& f) {
  if (f.faceColor.empty()) return true;  // not flat shading (its length is checked with the others')
  for (uint32_t t : f.visible)
    for (size_t i = 3 * size_t(t); i < 3 * size_t(t) + 3; ++i)
      if (!std::isfinite(f.faceColor[i])) return not_finite(r, "faceColor", i, f.faceColor[i], "triangle", "rgb");
  return true;
}

bool view_output(Report& r, const Frame& f) {
  const uint32_t T = f.list->triangleCount();
  if (f.visible.size() > T)
    return r.fail("visible has " + std::to_string(f.visible.size()) + " entries, more than the " + std::to_string(T) +
                  " triangles");
  return index_range(r, "visible", f.visible, T, "triangle", "triangles") && face_colors(r, f);
}

// Every vertex a drawn triangle uses must be inside the guard band with a usable
// depth and 1/w; vertices no triangle uses may hold anything.
bool screen_output(Report& r, const Frame& f) {
  const uint32_t N = f.vertexCount();
  if (!stream_lengths(r, f, N) ||
      !stream_length(r, "screenXY", f.screenXY.size(), 2 * size_t(N), "2 per vertex", true) ||
      !stream_length(r, "screenZ", f.screenZ.size(), N, "1 per vertex", true) ||
      !stream_length(r, "screenInvW", f.screenInvW.size(), N, "1 per vertex", true))
    return false;
  if (f.drawTris.size() != 3 * f.drawIds.size())
    return r.fail("drawTris has " + std::to_string(f.drawTris.size()) + " entries; expected 3 per drawId (" +
                  std::to_string(3 * f.drawIds.size()) + ")");
  if (!index_range(r, "drawTris", f.drawTris, uint32_t(f.screenZ.size()), "vertex", "vertices") ||
      !index_range(r, "drawIds", f.drawIds, f.list->triangleCount(), "triangle", "triangles"))
    return false;
  const int64_t limit = int64_t(kGuardBandPixels) * kSubpixel;
  for (size_t i = 0; i < f.drawTris.size(); ++i) {
    const uint32_t v = f.drawTris[i];
    for (int k = 0; k < 2; ++k)
      if (std::llabs(int64_t(f.screenXY[2 * v + k])) >= limit)
        return r.fail(element("screenXY", 2 * v + k) + " = " + std::to_string(f.screenXY[2 * v + k]) + " (vertex " +
                      std::to_string(v) + ") is outside the guard band: |x|, |y| must stay below " +
                      std::to_string(kGuardBandPixels) + " pixels, " + std::to_string(limit) + " in 1/256 pixel");
    if (!(f.screenZ[v] >= 0 && f.screenZ[v] <= 1))
      return r.fail(element("screenZ", v) + " = " + std::to_string(f.screenZ[v]) + " is outside 0..1 (window depth)");
    if (!(f.screenInvW[v] > 0 && std::isfinite(f.screenInvW[v])))
      return r.fail(element("screenInvW", v) + " = " + std::to_string(f.screenInvW[v]) +
                    " must be a positive finite 1/w");
  }
  return true;
}

// Any stage may write the framebuffer, not only raster; the depth test of this
// frame's raster stage reads the depth buffer as window depths in 0..1.
bool depth_buffer(Report& r, const Frame& f) {
  const Framebuffer& t = f.target;
  if (!t.depth) return true;
  for (size_t i = 0, n = size_t(t.width) * t.height; i < n; ++i)
    if (!(t.depth[i] >= 0 && t.depth[i] <= 1))
      return r.fail(element("depth", i) + " (pixel " + std::to_string(i % t.width) + ", " +
                    std::to_string(i / t.width) + ") = " + std::to_string(t.depth[i]) + " is outside 0..1");
  return true;
}

}  // namespace

bool check_after_stage(const Frame& f, Stage stage, std::string& message) {
  Report r{message, kStageNames[int(stage)]};
  const uint32_t V = f.list->vertexCount();
  switch (stage) {
    case Stage::Object:
    case Stage::World: return vertex_streams(r, f, V, false) && depth_buffer(r, f);
    case Stage::View: return vertex_streams(r, f, V, true) && view_output(r, f) && depth_buffer(r, f);
    case Stage::Screen: return screen_output(r, f) && depth_buffer(r, f);
    case Stage::Raster: return depth_buffer(r, f);
  }
  return true;
}

}  // namespace easel
