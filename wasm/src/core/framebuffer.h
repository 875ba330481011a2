// The framebuffer lives in linear memory; the page reads it in place or by copy.
#pragma once
#include <cstdint>
#include <vector>

namespace easel {

struct Framebuffer {
  int width = 0, height = 0;
  uint32_t* color = nullptr;     // RGBA8, R in the low byte, row 0 at the top
  float* depth = nullptr;        // window z in [0, 1]; null without a z-buffer
  bool reversed = false;         // depth: nearer is greater (DepthMode::Reversed), else less
  uint16_t* overdraw = nullptr;  // fragments per pixel; null unless the overdraw view is on
};

}  // namespace easel
