// The reference renderer: the pipeline's picture computed slowly and exactly, the
// yardstick every raster variant is measured against (docs/design.md, "Correctness and
// error").
//
//   - Transforms, lighting, clipping and interpolation in double, with GLM, from the
//     model's float numbers and the scene's float parameters onwards.
//   - Clipping in homogeneous clip space against near and far. The sides are not
//     clipped to (only at a band 2^40 pixels out, see clip.cpp): vertices are
//     snapped where they fall (to 1/256 pixel, rounding like the screen stage) and
//     edge functions are evaluated in 128-bit integers, so a triangle reaching 10^7
//     pixels off screen is decided exactly (coverage.h).
//   - Coverage: a pixel centre inside all three edges, the top-left rule on ties.
//   - Visibility: the nearest fragment wins, ties (window depths within 1e-13) to
//     the triangle drawn first (the list order), whether or not the pipeline's
//     z-buffer is on: this is the right picture, and a painter's-algorithm frame is
//     measured against it.
//   - Shading: the pipeline's formulas for each mode (lighting.h, raster/fragment.h)
//     in double. Wireframe is not drawn by the reference.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "reference/frame.h"

namespace easel {

struct Scene;

namespace reference {

constexpr uint32_t kNoTriangle = 0xffffffffu;

struct Picture {
  int width = 0, height = 0;
  std::vector<uint32_t> color;     // RGBA8, R in the low byte, row 0 at the top
  std::vector<double> depth;       // window depth of the winning fragment; 1 where none
  std::vector<uint16_t> coverage;  // triangles covering each pixel centre, no depth test
  std::vector<uint32_t> ids;       // the winning list triangle, or kNoTriangle
  Frame frame;                     // what was drawn: for probe() and the error
};

// Draws the scene with the options into `out` (its own buffers, never the
// pipeline's). False with a message when there is nothing it can draw.
bool render(const Scene& scene, const Options& options, Picture& out, std::string& error);

// What the reference computed at pixel (x, y): the winning triangle, its window
// depth, the screen-space barycentrics b, the perspective-correct weights l and
// the texture coordinates there. False where no triangle covers the pixel.
struct Sample {
  uint32_t id = kNoTriangle;
  double z = 1;
  glm::dvec3 b{0.0}, l{0.0};
  glm::dvec2 uv{0.0};
};
bool probe(const Picture& picture, int x, int y, Sample& out);

}  // namespace reference
}  // namespace easel
