// The overdraw view: how many fragments reached each pixel, with no depth test,
// as a heat map. With an exact fill rule a closed mesh seen from outside shows its
// depth complexity (front and back layers); a seam of double hits or a gap of
// background along shared edges is a fill-rule bug made visible.
#include <algorithm>
#include <cstdint>

#include "pipeline/raster/raster.h"

namespace easel {

namespace {

// RGBA8 with R in the low byte: 0xAABBGGRR.
constexpr uint32_t kCalm = 0xff8c9a3cu;  // 1: drawn once, a quiet teal
constexpr uint32_t kWarn = 0xff26b4f0u;  // 2: amber
constexpr uint32_t kHot = 0xff3032e6u;   // 3 or more: red

}  // namespace

void resolve_overdraw(Frame& f) {
  const Framebuffer& t = f.target;
  if (!t.overdraw) return;
  const uint32_t heat[4] = {f.options->background, kCalm, kWarn, kHot};
  const size_t n = size_t(t.width) * t.height;
  for (size_t p = 0; p < n; ++p) t.color[p] = heat[std::min<uint16_t>(t.overdraw[p], 3)];
}

}  // namespace easel
