// The reference renderer's frame: the pipeline's scene, camera and lighting, carried
// in double precision from the model's own float numbers onwards.
//
// The reference is the yardstick, not a pipeline to learn speed from, so it keeps
// a vertex as one record of GLM doubles: clearer to check by eye than streams.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/texture.h"
#include "pipeline/options.h"

namespace easel {
namespace reference {

// One vertex: view space and clip space, then (once drawn) screen space.
struct Vertex {
  glm::dvec4 clip{0.0};
  glm::dvec3 pos{0.0};  // view space
  glm::dvec3 nrm{0.0};  // unit normal, view space (zero stays zero)
  glm::dvec3 tan{0.0};  // unit tangent, view space (bump)
  glm::dvec3 col{1.0};  // what the pipeline's colour stream holds: lit (Gouraud,
                        // textured) or the model's colour (flat, Phong)
  glm::dvec2 uv{0.0};
  int64_t x = 0, y = 0;  // snapped to 1/256 pixel, y down
  double z = 0;          // window depth in [0, 1]
  double invW = 0;       // 1 / w_clip
};

struct Light {
  bool point = false;
  glm::dvec3 vector{0, 0, 1};  // view space: towards the light, or its position
  glm::dvec3 color{1.0};
};

struct Material {
  glm::dvec3 albedo{0.8};
  double ambient = 0.12, diffuse = 0.85, specular = 0.35, shininess = 32;
};

struct Frame {
  Options options;  // as drawn: near and far fitted like the pipeline's
  int width = 0, height = 0;
  glm::dmat4 view{1.0}, proj{1.0};
  std::vector<Light> lights;
  Material material;
  const Texture* texture = nullptr;  // null when the scene has none
  const float* heightMap = nullptr;
  bool modelColors = false;

  std::vector<Vertex> vertices;       // the list's vertices, then those clipping makes
  uint32_t listVertices = 0;          // how many of them are the list's
  std::vector<uint32_t> indices;      // 3 per list triangle
  std::vector<glm::dvec3> faceColor;  // flat shading, per list triangle
  std::vector<uint32_t> visible;      // list triangles kept by culling, in order
  std::vector<uint32_t> drawTris;     // 3 vertices per triangle to draw, in draw order
  std::vector<uint32_t> drawIds;      // the list triangle each came from
};

}  // namespace reference
}  // namespace easel
