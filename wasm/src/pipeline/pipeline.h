// The pipeline: owns the frame's streams and framebuffers, decides which streams
// the active stages need, and runs the stages.
#pragma once
#include <cstdint>

#include "pipeline/frame.h"
#include "pipeline/options.h"
#include "scene/scene.h"

namespace easel {

struct FrameStats {
  uint32_t trianglesIn = 0, trianglesDrawn = 0;
  double pixelsWritten = 0;
  uint32_t allocations = 0;  // heap allocations during the last frame
  uint32_t streams = 0;      // StreamBit set that existed in the last frame
  double streamBytes = 0;    // what the list, the frame's streams and the framebuffers hold
  int threads = 1;           // how many the raster stage drew on
};

class Pipeline {
 public:
  Options options;
  Scene scene;

  // Assembles the triangle list, sizes the streams the options need and clears
  // colour buffer `target` (0 or 1), depth and overdraw.
  void beginFrame(int target);
  // A frame that a renderer of the page's own draws whole (the WebGL2 baseline):
  // the list assembled, the camera fitted and the constants set, colour buffer
  // `target` sized, and no stream filled. It ends with endFrame.
  void beginOutsideFrame(int target);
  void runStage(Stage stage);
  // The object, world and view stages' reference variants as one pass
  // (stage_model_view): for a frame in which none of them runs other code.
  void runModelView();
  void endFrame();

  const FrameStats& stats() const { return stats_; }
  // How long the last beginFrame spent clearing the colour, depth and overdraw
  // buffers, in ms: the profiler's row of its own, apart from the frame's setup.
  double clearMs() const { return clearMs_; }
  uint32_t* colorBuffer(int target) { return color_[target].data(); }
  // The frame, with the list's object-space vertices in its position, normal and
  // tangent streams if no stage has written them yet (fillStreams).
  Frame& frame();

  // The streams the active stages read or write, from the options and the scene.
  uint32_t neededStreams() const;

 private:
  void prepare(uint32_t streams);
  size_t streamBytes() const;
  void fillStreams(uint32_t streams);
  void fillObjectSpace();
  void sizeTargets(uint32_t streams);

  TriangleList list_;
  Frame frame_;
  Stream<uint32_t> color_[2];
  Stream<float> depth_;
  Stream<uint16_t> overdraw_;
  FrameStats stats_;
  uint64_t allocationsAtBegin_ = 0;
  Options fitted_;            // the options with near/far fitted to the scene
  bool outside_ = false;      // the frame is drawn by the page's own renderer
  bool listPending_ = false;  // position, normal and tangent still to be filled from the list
  double clearMs_ = 0;
};

}  // namespace easel
