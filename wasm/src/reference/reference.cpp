// The reference renderer's raster stage and its entry point (see reference.h).
#include "reference/reference.h"

#include "reference/coverage.h"
#include "reference/geometry.h"
#include "reference/shade.h"
#include "scene/scene.h"

namespace easel {
namespace reference {

namespace {

// The overdraw view's heat map: 1, 2, 3 or more (pipeline/raster/overdraw.cpp).
constexpr uint32_t kHeat[3] = {0xff8c9a3cu, 0xff26b4f0u, 0xff3032e6u};

// Window depths closer than this are one depth. Two coplanar triangles interpolate
// their common plane with a few units of double rounding (~1e-16) each; treated as
// equal, the first drawn keeps the pixel, as in exact arithmetic. This is the
// reference's depth resolution: at distance 1,000 with near 0.01 it is 1e-5 units.
constexpr double kDepthTie = 1e-13;

// Does a fragment at `depth` win over what the pixel holds? An empty pixel (depth 1)
// takes anything nearer than the far plane, as the pipeline's cleared z-buffer does.
bool nearer(double depth, double held, bool empty) { return empty ? depth < held : depth < held - kDepthTie; }

bool edges_of(const Frame& f, const uint32_t* v, Edges& g) {
  const int64_t X[3] = {f.vertices[v[0]].x, f.vertices[v[1]].x, f.vertices[v[2]].x};
  const int64_t Y[3] = {f.vertices[v[0]].y, f.vertices[v[1]].y, f.vertices[v[2]].y};
  return setup_edges(X, Y, f.width, f.height, g);
}

glm::dvec3 depths(const Frame& f, const uint32_t* v) {
  return glm::dvec3(f.vertices[v[0]].z, f.vertices[v[1]].z, f.vertices[v[2]].z);
}

// Barycentrics from the exact edge values: each rounds once, to 53 bits.
glm::dvec3 barycentrics(const Wide* e, const Edges& g) {
  return glm::dvec3(double(e[0]), double(e[1]), double(e[2])) / double(g.area);
}

// Every covered centre counts (no depth test); the nearest fragment is kept, and
// on equal depth the one drawn first, as the pipeline's strict z test means to.
void draw_triangle(Picture& out, const uint32_t* v, uint32_t id) {
  const Frame& f = out.frame;
  Edges g;
  if (!edges_of(f, v, g)) return;
  const TriangleSetup s = setup_triangle(f, v);
  const glm::dvec3 z = depths(f, v);
  const bool countOnly = f.options.debug == Debug::Overdraw;
  for_each_covered(g, [&](int x, int y, const Wide* e) {
    const size_t p = size_t(y) * f.width + x;
    out.coverage[p] += out.coverage[p] != 0xffff;
    const glm::dvec3 b = barycentrics(e, g);
    const double depth = glm::dot(b, z);  // window depth is affine in screen space
    if (!nearer(depth, out.depth[p], out.ids[p] == kNoTriangle)) return;
    out.depth[p] = depth;
    out.ids[p] = id;
    if (!countOnly) out.color[p] = shade(f, v, id, s, b, depth);
  });
}

void resolve_overdraw(Picture& out) {
  for (size_t p = 0; p < out.color.size(); ++p)
    if (out.coverage[p]) out.color[p] = kHeat[std::min<int>(out.coverage[p], 3) - 1];
}

}  // namespace

bool render(const Scene& scene, const Options& options, Picture& out, std::string& error) {
  if (options.shading == Shading::Wireframe) {
    error = "reference: wireframe is not drawn by the reference renderer; choose a shading with triangles";
    return false;
  }
  Frame& f = out.frame;
  build_frame(scene, options, f);
  clip_and_project(f);
  const size_t n = size_t(f.width) * f.height;
  out.width = f.width;
  out.height = f.height;
  out.color.assign(n, options.background);
  out.depth.assign(n, 1.0);
  out.coverage.assign(n, 0);
  out.ids.assign(n, kNoTriangle);
  for (size_t i = 0; i < f.drawIds.size(); ++i) draw_triangle(out, &f.drawTris[3 * i], f.drawIds[i]);
  if (options.debug == Debug::Overdraw) resolve_overdraw(out);
  return true;
}

// The same decision as render(), for one pixel, keeping what it was made from.
bool probe(const Picture& picture, int x, int y, Sample& out) {
  const Frame& f = picture.frame;
  out = Sample{};
  if (x < 0 || y < 0 || x >= picture.width || y >= picture.height) return false;
  for (size_t i = 0; i < f.drawIds.size(); ++i) {
    const uint32_t* v = &f.drawTris[3 * i];
    Edges g;
    if (!edges_of(f, v, g) || x < g.minX || x > g.maxX || y < g.minY || y > g.maxY) continue;
    Wide e[3];
    for (int k = 0; k < 3; ++k) e[k] = g.e0[k] + g.stepX[k] * (x - g.minX) + g.stepY[k] * (y - g.minY);
    if (!inside(e, g.tieIn)) continue;
    const glm::dvec3 b = barycentrics(e, g);
    const double z = glm::dot(b, depths(f, v));
    if (!nearer(z, out.z, out.id == kNoTriangle)) continue;
    const glm::dvec3 l = perspective_weights(f, v, b);
    out = Sample{f.drawIds[i], z, b, l,
                 l.x * f.vertices[v[0]].uv + l.y * f.vertices[v[1]].uv + l.z * f.vertices[v[2]].uv};
  }
  return out.id != kNoTriangle;
}

}  // namespace reference
}  // namespace easel
