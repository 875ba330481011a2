// Procedural textures. Each is a pattern over the unit square, (s, t) in [0, 1)^2,
// sampled once at every texel's centre, so that the same texture comes out at any
// size. Every pattern repeats seamlessly across the square's edges, as Wrap::Repeat
// expects.
#include "scene/textures.h"

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace easel {

namespace {

// RGBA8 with R in the low byte and alpha 255 (the byte order of ImageData).
uint32_t pack(glm::vec3 c) {
  const glm::uvec3 b(glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f);
  return b.x | (b.y << 8) | (b.z << 16) | 0xff000000u;
}

// A well-mixed 32-bit hash of a lattice point, as a number in [0, 1].
float hash01(int x, int y, uint32_t seed) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return float(h) / 4294967295.0f;
}

// Eight by eight squares in two colours.
glm::vec3 checker(float s, float t) {
  const bool odd = (int(s * 8) + int(t * 8)) & 1;
  return odd ? glm::vec3(0.20f, 0.36f, 0.47f) : glm::vec3(0.95f, 0.91f, 0.82f);
}

// Eight rows of four bricks, every other row shifted by half a brick, with mortar
// along the bottom and left of each brick. Each brick's shade varies a little.
glm::vec3 bricks(float s, float t) {
  const float kMortar = 1.0f / 64;  // joint width, as a fraction of the texture
  const float row = t * 8;
  const int r = int(row);
  const float column = s * 4 + (r & 1 ? 0.5f : 0.0f);
  const int c = int(column) % 4;  // the half brick past the right edge is brick 0
  if (row - r < kMortar * 8 || column - std::floor(column) < kMortar * 4) return {0.78f, 0.76f, 0.71f};
  const float shade = 0.85f + 0.3f * hash01(c, r, 7);
  return shade * glm::vec3(0.62f, 0.27f, 0.18f);
}

// Value noise: random values at the integer points of a lattice of `cells` x `cells`
// (wrapping around, so that it tiles), blended between them with the quintic
// 6x^5 - 15x^4 + 10x^3, whose first and second derivatives vanish at the lattice
// points: no creases.
float value_noise(float s, float t, int cells, uint32_t seed) {
  const float x = s * cells, y = t * cells;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  auto fade = [](float f) { return f * f * f * (f * (f * 6 - 15) + 10); };
  const float fx = fade(x - x0), fy = fade(y - y0);
  auto at = [&](int i, int j) { return hash01((i % cells + cells) % cells, (j % cells + cells) % cells, seed); };
  const float bottom = glm::mix(at(x0, y0), at(x0 + 1, y0), fx);
  const float top = glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx);
  return glm::mix(bottom, top, fy);
}

// Five octaves of value noise, each twice the frequency and half the amplitude of
// the one before (fractal noise), shown as a ramp from slate to sand.
glm::vec3 noise(float s, float t) {
  const uint32_t kSeed = 1975;
  float sum = 0, amplitude = 1, total = 0;
  for (int octave = 0, cells = 4; octave < 5; ++octave, cells *= 2, amplitude /= 2) {
    sum += amplitude * value_noise(s, t, cells, kSeed + octave);
    total += amplitude;
  }
  const float n = glm::clamp((sum / total - 0.5f) * 1.6f + 0.5f, 0.0f, 1.0f);  // widen the middle
  return glm::mix(glm::vec3(0.16f, 0.21f, 0.30f), glm::vec3(0.93f, 0.86f, 0.70f), n);
}

void fill(Texture& out, int size, glm::vec3 (*pattern)(float, float)) {
  out.width = out.height = size;
  out.texels.resize(size_t(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      out.texels[size_t(y) * size + x] = pack(pattern((x + 0.5f) / size, (y + 0.5f) / size));
}

}  // namespace

bool make_texture(const std::string& name, int size, Texture& out) {
  static const struct {
    const char* name;
    glm::vec3 (*pattern)(float, float);
  } kTextures[] = {{"checker", checker}, {"bricks", bricks}, {"noise", noise}};
  for (const auto& texture : kTextures)
    if (name == texture.name) {
      fill(out, size, texture.pattern);
      return true;
    }
  return false;
}

// Luminance with the Rec. 709 weights: Y = 0.2126 R + 0.7152 G + 0.0722 B.
std::vector<float> height_from_luminance(const Texture& t) {
  std::vector<float> heights(t.texels.size());
  for (size_t k = 0; k < heights.size(); ++k) {
    const uint32_t c = t.texels[k];
    const float y = 0.2126f * (c & 0xff) + 0.7152f * ((c >> 8) & 0xff) + 0.0722f * ((c >> 16) & 0xff);
    heights[k] = std::fmin(y / 255.0f, 1.0f);
  }
  return heights;
}

}  // namespace easel
