#include "pipeline/pipeline.h"

#include <algorithm>

#include "core/allocations.h"
#include "core/clock.h"
#include "pipeline/camera.h"
#include "pipeline/lines.h"
#include "pipeline/raster/raster.h"
#include "pipeline/stages.h"

namespace easel {

namespace {

bool needs_normals(const Options& o) {
  return o.debug == Debug::Normals || (o.shading != Shading::Wireframe && o.shading != Shading::Flat);
}

}  // namespace

uint32_t Pipeline::neededStreams() const {
  const Options& o = options;
  uint32_t s = kPosition;
  if (needs_normals(o)) s |= kNormal;
  bool litPerVertex = o.shading == Shading::Gouraud || o.shading == Shading::Textured;
  bool modelColors = scene.hasColors() && o.shading != Shading::Wireframe;
  if (litPerVertex || o.shading == Shading::Flat || modelColors) s |= kColor;
  if (o.shading == Shading::Textured || o.shading == Shading::Bump) s |= kUV;
  if (o.shading == Shading::Bump) s |= kTangent | kNormal | kUV;
  if (o.zbuffer && o.shading != Shading::Wireframe && o.debug != Debug::Overdraw) s |= kDepth;
  return s;
}

// Every vertex stream the stages need, sized, and filled from the list so that a
// stage replaced by the page's own code finds them ready and whole. The streams the
// object stage writes (position, normal, tangent) are filled only when something
// other than a reference first stage reads them (objectSpace): the object stage and
// the one model-view pass read the list, and write every entry.
void Pipeline::fillStreams(uint32_t streams) {
  const size_t V = list_.vertexCount();
  const Shading s = options.shading;
  Frame& f = frame_;
  fit_stream(f.position, list_.positions.size(), true);
  fit_stream(f.normal, list_.normals.size(), (streams & kNormal) && !list_.normals.empty());
  fit_stream(f.tangent, list_.tangents.size(), (streams & kTangent) && !list_.tangents.empty());
  listPending_ = true;
  copy_stream(f.uv, list_.uvs, streams & kUV);
  // Model colours are the albedo that the view stage lights in place; without them
  // only per-vertex lighting needs a colour stream (flat lights faces).
  if (list_.hasColors()) copy_stream(f.color, list_.colors, streams & kColor);
  else fit_stream(f.color, 3 * V, (streams & kColor) && (s == Shading::Gouraud || s == Shading::Textured));
  fit_stream(f.faceColor, 3 * size_t(list_.triangleCount()), s == Shading::Flat);
  if (s != Shading::Wireframe) Stream<float>().swap(f.lines);
}

void Pipeline::sizeTargets(uint32_t streams) {
  const size_t pixels = size_t(options.width) * options.height;
  Framebuffer& t = frame_.target;
  t.width = options.width;
  t.height = options.height;
  t.depth = fit_stream(depth_, pixels, streams & kDepth);
  t.overdraw = fit_stream(overdraw_, pixels, options.debug == Debug::Overdraw);
  for (Stream<uint32_t>& c : color_) c.resize(pixels);
}

// What every frame starts with: the list, the fitted camera, the constants.
void Pipeline::prepare(uint32_t streams) {
  allocationsAtBegin_ = allocation_count();
  list_.assemble(scene, streams);
  fitted_ = options;
  fitted_.camera = fitted_camera(scene, options);
  frame_.list = &list_;
  frame_.options = &fitted_;
  frame_.streams = streams;
  frame_.material = scene.material;
  frame_.lights = scene.lights;
  set_frame_constants(frame_);
  frame_.texture = scene.texture.empty() ? nullptr : &scene.texture;
  frame_.heightMap = scene.heightMap.empty() ? nullptr : scene.heightMap.data();
  frame_.trianglesIn = list_.triangleCount();
  frame_.trianglesDrawn = 0;
  frame_.pixelsWritten = 0;
  frame_.threads = 1;
}

void Pipeline::fillObjectSpace() {
  if (!listPending_) return;
  listPending_ = false;
  Frame& f = frame_;
  std::copy(list_.positions.begin(), list_.positions.end(), f.position.begin());
  if (!f.normal.empty()) std::copy(list_.normals.begin(), list_.normals.end(), f.normal.begin());
  if (!f.tangent.empty()) std::copy(list_.tangents.begin(), list_.tangents.end(), f.tangent.begin());
}

Frame& Pipeline::frame() {
  fillObjectSpace();
  return frame_;
}

void Pipeline::beginFrame(int target) {
  outside_ = false;
  const uint32_t streams = neededStreams();
  prepare(streams);
  fillStreams(streams);
  sizeTargets(streams);
  Framebuffer& t = frame_.target;
  t.color = color_[target].data();
  const size_t pixels = size_t(t.width) * t.height;
  const double start = now_ms();
  std::fill(t.color, t.color + pixels, options.background);
  t.reversed = fitted_.depth == DepthMode::Reversed;
  if (t.depth) std::fill(t.depth, t.depth + pixels, t.reversed ? 0.0f : 1.0f);  // the far plane
  if (t.overdraw) std::fill(t.overdraw, t.overdraw + pixels, uint16_t(0));
  clearMs_ = now_ms() - start;
}

void Pipeline::beginOutsideFrame(int target) {
  listPending_ = false;  // no stream is filled
  prepare(neededStreams());
  fitted_.depth = DepthMode::Standard;  // the page's renderer tests depth its own way
  outside_ = true;
  for (Stream<uint32_t>& c : color_) c.resize(size_t(options.width) * options.height);
  Framebuffer& t = frame_.target;
  t.width = options.width;
  t.height = options.height;
  t.color = color_[target].data();
  t.depth = nullptr;  // the page's renderer keeps its own depth
  // The overdraw view: the page's renderer writes its counts here, and the frame's
  // end turns them into the same heat map as ours.
  t.overdraw = fit_stream(overdraw_, size_t(t.width) * t.height, options.debug == Debug::Overdraw);
}

void Pipeline::runStage(Stage stage) {
  if (stage != Stage::Object) fillObjectSpace();
  listPending_ = false;  // the object stage reads the list and writes every entry
  switch (stage) {
    case Stage::Object: return stage_object(frame_);
    case Stage::World: return stage_world(frame_);
    case Stage::View: return stage_view(frame_);
    case Stage::Screen: return stage_screen(frame_);
    case Stage::Raster:
      if (options.shading == Shading::Wireframe) {
        edges_to_lines(frame_);
        raster_wire(frame_);
      } else if (options.raster == RasterVariant::DDA) raster_dda(frame_);
      else raster_halfspace(frame_);
      if (frame_.target.overdraw) resolve_overdraw(frame_);
      return;
  }
}

void Pipeline::runModelView() {
  listPending_ = false;
  stage_model_view(frame_);
}

// The memory a scene costs beyond the module's own: the capacity of every stream
// and buffer, which stays from frame to frame (the streams keep theirs).
size_t Pipeline::streamBytes() const {
  size_t n = 0;
  auto add = [&n](const auto&... s) { ((n += s.capacity() * sizeof(*s.data())), ...); };
  const Frame& f = frame_;
  const TriangleList& l = list_;
  add(l.positions, l.normals, l.colors, l.uvs, l.tangents, l.indices);
  add(f.position, f.normal, f.color, f.uv, f.tangent, f.faceColor, f.visible, f.sortKeys);
  add(f.screenXY, f.screenZ, f.screenInvW, f.drawTris, f.drawIds, f.lines, f.outcodes);
  add(color_[0], color_[1], depth_, overdraw_);
  return n;
}

void Pipeline::endFrame() {
  if (outside_) resolve_overdraw(frame_);
  stats_.trianglesIn = frame_.trianglesIn;
  // Whoever ran the screen stage; an outside renderer is handed every triangle.
  stats_.trianglesDrawn = outside_ ? frame_.trianglesIn : uint32_t(frame_.drawIds.size());
  stats_.pixelsWritten = double(frame_.pixelsWritten);
  stats_.streams = frame_.streams;
  stats_.streamBytes = double(streamBytes());
  stats_.threads = frame_.threads;
  stats_.allocations = uint32_t(allocation_count() - allocationsAtBegin_);
}

}  // namespace easel
