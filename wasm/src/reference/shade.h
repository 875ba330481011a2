// The reference renderer's shading: the pipeline's lighting model (pipeline/
// lighting.h), texture sampling (raster/texture_sample.h) and per-mode pixel
// shading (raster/fragment.h), the same formulas in double.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "reference/frame.h"

namespace easel {
namespace reference {

// I = ka*albedo + sum over lights of (kd*max(N.L,0)*albedo + ks*max(R.V,0)^n) * light,
// at view-space point p with unit normal n, clamped to 1.
glm::dvec3 phong(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& albedo, const Frame& f);

// Texel colour at uv (0..1 per channel), and the height map's slope there.
glm::dvec3 sample(const Texture& t, glm::dvec2 uv);
glm::dvec2 height_gradient(const float* h, const Texture& t, glm::dvec2 uv);

// 0..1 to RGBA8 like the pipeline: round(c * 255), clamped, alpha 255; NaN gives 0.
uint32_t pack_rgb(const glm::dvec3& c);

// Perspective-correct weights from screen-space barycentrics b of vertices v:
//   l_i = (b_i / w_i) / sum_j (b_j / w_j).
glm::dvec3 perspective_weights(const Frame& f, const uint32_t* v, const glm::dvec3& b);

// What the pipeline computes once per triangle (bump: which way +v runs).
struct TriangleSetup {
  double handedness = 1;
};
TriangleSetup setup_triangle(const Frame& f, const uint32_t* v);

// The colour of the fragment of triangle v (list triangle id) at barycentrics b,
// window depth z, for the frame's shading mode or debug view (not overdraw).
uint32_t shade(const Frame& f, const uint32_t* v, uint32_t id, const TriangleSetup& s, const glm::dvec3& b, double z);

}  // namespace reference
}  // namespace easel
