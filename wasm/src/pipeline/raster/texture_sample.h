// Texture sampling: nearest and bilinear filtering, repeat and clamp wrapping.
//
// Conventions: u runs along a row, v down the rows, and (u, v) = (0, 0) is the
// top-left corner of texel row 0 (the first row stored). Texel (i, j) covers
// [i, i+1) x [j, j+1) in texel units, so its centre is at (i + 0.5, j + 0.5): a
// sample at a texel centre returns that texel exactly, in both filters.
#pragma once
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/simd.h"
#include "core/texture.h"

namespace easel {
namespace raster {

// An RGBA8 texel (R in the low byte) to linear 0..1 floats. Alpha is not used.
inline glm::vec3 unpack_rgb(uint32_t c) {
  return glm::vec3(float(c & 0xff), float((c >> 8) & 0xff), float((c >> 16) & 0xff)) * (1.0f / 255.0f);
}

// Where a coordinate lands in [0, 1]. Repeat keeps the fractional part, clamp the
// edge. Precision: u = 10^4 in float has only 10 bits after the binary point left.
// Multiplying first (u * 512 = 5.12e6) and wrapping after would push more of those
// bits out of the mantissa; taking u - floor(u) first is exact (the fraction of a
// float is representable), so no more precision is lost than the input already lost.
inline float wrap_unit(float u, Wrap wrap) {
  // Repeat: in [0, 1], and can round up to exactly 1 for tiny negatives.
  float r = wrap == Wrap::Clamp ? glm::clamp(u, 0.0f, 1.0f) : u - std::floor(u);
  // A uv that overflowed to infinity interpolates to NaN: sample texel 0, never
  // memory outside the texture.
  return r >= 0.0f && r <= 1.0f ? r : 0.0f;
}

// A texel index back into [0, n): repeat wraps around, clamp sticks to the edge.
// Inputs are at most one texel outside (see the callers), so one step suffices.
inline int wrap_index(int i, int n, Wrap wrap) {
  if (wrap == Wrap::Clamp) return i < 0 ? 0 : (i >= n ? n - 1 : i);
  return i < 0 ? i + n : (i >= n ? i - n : i);
}

// The four texels around a point and its position between them.
struct Footprint {
  int x0, x1, y0, y1;  // texel columns and rows, already wrapped
  float fx, fy;        // weights of x1 and y1
};

// Bilinear footprint of (u, v) on a w x h grid. The sample position in texel
// units is u*w - 0.5: texel centres sit at half-integers, so the texel whose centre
// is just left of the point is floor(u*w - 0.5).
inline Footprint footprint(float u, float v, int w, int h, Wrap wrap) {
  float x = wrap_unit(u, wrap) * float(w) - 0.5f;  // in [-0.5, w - 0.5]
  float y = wrap_unit(v, wrap) * float(h) - 0.5f;
  float fx0 = std::floor(x), fy0 = std::floor(y);
  int ix = int(fx0), iy = int(fy0);  // in [-1, w - 1]
  return {wrap_index(ix, w, wrap),
          wrap_index(ix + 1, w, wrap),
          wrap_index(iy, h, wrap),
          wrap_index(iy + 1, h, wrap),
          x - fx0,
          y - fy0};
}

// Nearest: the texel that contains the point, i.e. floor(u * w).
inline int nearest_index(float u, int n, Wrap wrap) {
  return wrap_index(int(std::floor(wrap_unit(u, wrap) * float(n))), n, wrap);
}

// unpack_rgb with r, g, b in lanes 0 to 2 (alpha in 3): the bytes spread to a lane
// each by one shuffle, then the same conversion and product, three channels at once.
inline f4 unpack_lanes(uint32_t c) {
  using u8x16 = uint8_t __attribute__((vector_size(16)));
  const u8x16 bytes = u8x16(i4{} + int32_t(c)), zero = {};
  const u8x16 spread = __builtin_shufflevector(bytes, zero, 0, 16, 16, 16, 1, 16, 16, 16, 2, 16, 16, 16, 3, 16, 16, 16);
  return float_lanes(i4(spread)) * (1.0f / 255.0f);
}

// glm::mix(a, b, w) on lanes: a * (1 - w) + b * w, as glm works it out.
inline f4 mix_lanes(f4 a, f4 b, float w) { return a * splat<f4>(1.0f - w) + b * splat<f4>(w); }

// The texel colour at uv, r g b in lanes 0 to 2: each channel is unpack_rgb's
// conversion and glm::mix's blends of a glm::vec3, in their order, three at once.
inline f4 sample_lanes(const Texture& t, glm::vec2 uv) {
  const uint32_t* px = t.texels.data();
  if (t.filter == Filter::Nearest)
    return unpack_lanes(px[nearest_index(uv.y, t.height, t.wrap) * t.width + nearest_index(uv.x, t.width, t.wrap)]);
  const Footprint q = footprint(uv.x, uv.y, t.width, t.height, t.wrap);
  const f4 top = mix_lanes(unpack_lanes(px[q.y0 * t.width + q.x0]), unpack_lanes(px[q.y0 * t.width + q.x1]), q.fx);
  const f4 bot = mix_lanes(unpack_lanes(px[q.y1 * t.width + q.x0]), unpack_lanes(px[q.y1 * t.width + q.x1]), q.fx);
  return mix_lanes(top, bot, q.fy);
}

// The height map's slope at (u, v), in height units per texel. The map (one float
// per texel, the texture's size and wrapping) is read as the bilinear patch through
// the four texels around the point, the same footprint as a bilinear texel fetch,
// and differentiated: d/dx of mix(mix(h00, h10, fx), mix(h01, h11, fx), fy) is
// mix(h10 - h00, h11 - h01, fy), and likewise in y. Four reads; the slope jumps
// where one texel cell meets the next, which the eye reads as the texel grid only
// under strong magnification.
inline glm::vec2 height_gradient(const float* h, const Texture& t, glm::vec2 uv) {
  Footprint q = footprint(uv.x, uv.y, t.width, t.height, t.wrap);
  float h00 = h[q.y0 * t.width + q.x0], h10 = h[q.y0 * t.width + q.x1];
  float h01 = h[q.y1 * t.width + q.x0], h11 = h[q.y1 * t.width + q.x1];
  return glm::vec2(glm::mix(h10 - h00, h11 - h01, q.fy), glm::mix(h01 - h00, h11 - h10, q.fx));
}

}  // namespace raster
}  // namespace easel
