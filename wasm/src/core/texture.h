// An RGBA8 texture and how it is sampled.
#pragma once
#include <cstdint>
#include <vector>

namespace easel {

enum class Filter : int { Nearest = 0, Bilinear = 1 };
enum class Wrap : int { Repeat = 0, Clamp = 1 };

struct Texture {
  int width = 0, height = 0;
  std::vector<uint32_t> texels;  // RGBA8, R in the low byte, row 0 at v = 0
  Filter filter = Filter::Bilinear;
  Wrap wrap = Wrap::Repeat;
  bool empty() const { return texels.empty(); }
};

}  // namespace easel
