// Per-pixel shading, shared by every triangle rasterizer: the one place that turns
// a pixel's screen-space barycentrics into a colour, for each shading mode and
// debug view.
//
// A shader is a small struct with
//   triangle(v, id)  per-triangle setup: load the three vertices' attributes
//   shade(b, z)      per pixel: b = screen-space barycentrics of v[0], v[1], v[2]
//                    (they sum to 1), z = the interpolated window depth
// or, for the shaders that light every pixel (kBatched), instead of shade()
//   add(color, p, b) per pixel: the fragment's surface, lit later with three others
//   finish(color)    after the last triangle: light the fragments still waiting
// The rasterizers are templates over the shader (with_shader picks it once per
// frame), so there is no virtual call and no switch per pixel.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <glm/glm.hpp>

#include "core/clock.h"
#include "core/threads.h"
#include "pipeline/frame.h"
#include "pipeline/lighting.h"
#include "pipeline/raster/bands.h"
#include "pipeline/raster/interpolate.h"
#include "pipeline/raster/texture_sample.h"

namespace easel {
namespace raster {

// The overdraw view: count fragments, shade nothing (see write_fragment).
struct OverdrawCount {
  static constexpr bool kCountOnly = true;
  static constexpr bool kBatched = false;
  static constexpr bool kFourAtOnce = false;
  explicit OverdrawCount(const Frame&) {}
  void triangle(const uint32_t*, uint32_t) {}
  uint32_t shade(glm::vec3, float) const { return 0; }
};

struct ShaderBase {
  static constexpr bool kCountOnly = false;
  static constexpr bool kBatched = false;
  static constexpr bool kFourAtOnce = false;  // has shade4(b): four pixels' colours, a pixel a lane
};

// What the lighting model needs at one fragment, in view space, each vector's x y z
// in lanes 0 to 2.
struct Surface {
  f4 point, normal, albedo;  // normal: unit
};

// Up to four fragments waiting to be lit, each with its pixel and surface. The
// lighting model runs on all four lanes at once (lighting.h), and each lane does the
// one-lane code's IEEE operations in the same order, so every colour has the bits it
// would have lit alone. Fragments are written in the order they came, so of two for
// one pixel the later still wins.
class LitBatch {
 public:
  bool add(int pixel, const Surface& s) {
    pixels_[count_] = pixel;
    point_[count_] = s.point, normal_[count_] = s.normal, albedo_[count_] = s.albedo;
    return ++count_ == 4;
  }
  // Lights the waiting fragments into color. Lanes past the last hold an earlier
  // batch's values; they are lit too, and nothing is written from them.
  void light(uint32_t* color, const Material& m, const Lights& lights) {
    if (count_ == 0) return;
    const i4 c = pack_rgb(phong<f4>(transpose3(point_), transpose3(normal_), transpose3(albedo_), m, lights));
    for (int k = 0; k < count_; ++k) color[pixels_[k]] = uint32_t(c[k]);
    count_ = 0;
  }

 private:
  f4 point_[4] = {}, normal_[4] = {}, albedo_[4] = {};
  int pixels_[4] = {};
  int count_ = 0;
};

// A shader that lights every pixel: Surf gives each fragment's surface, LitBatch
// lights them four at a time.
// A Surf with kFourAtOnce also gives the surfaces of four pixels at once, a pixel a
// lane (write_fragments).
template <class Surf>
struct LitPerPixel : ShaderBase {
  static constexpr bool kBatched = true;
  static constexpr bool kFourAtOnce = Surf::kFourAtOnce;
  const Frame& f;
  Surf surface;
  LitBatch batch;
  explicit LitPerPixel(const Frame& fr) : f(fr), surface(fr) {}
  void triangle(const uint32_t* v, uint32_t id) { surface.triangle(v, id); }
  void add(uint32_t* color, int p, glm::vec3 b) {
    if (batch.add(p, surface.at(b))) batch.light(color, f.material, f.lights);
  }
  void finish(uint32_t* color) { batch.light(color, f.material, f.lights); }
  i4 shade4(const Vec3<f4>& b) const {
    Vec3<f4> point, normal, albedo;
    surface.at(b, point, normal, albedo);
    return pack_rgb(phong<f4>(point, normal, albedo, f.material, f.lights));
  }
};

// Flat: one lit colour per triangle, from the view stage.
struct FlatShader : ShaderBase {
  const float* face;
  uint32_t c = 0;
  static constexpr bool kFourAtOnce = true;
  explicit FlatShader(const Frame& f) : face(f.faceColor.data()) {}
  void triangle(const uint32_t*, uint32_t id) { c = pack_rgb(load3(face, id)); }
  uint32_t shade(glm::vec3, float) const { return c; }
  i4 shade4(const Vec3<f4>&) const { return i4{} + int32_t(c); }
};

// Gouraud: the view stage lit each vertex; blend the three colours.
struct GouraudShader : ShaderBase {
  const Frame& f;
  Perspective persp;
  CornerLanes color;
  explicit GouraudShader(const Frame& fr) : f(fr) {}
  void triangle(const uint32_t* v, uint32_t) {
    persp.load(f, v);
    if (f.color.empty()) color.fill(glm::vec3(1.0f));
    else color.load(f.color.data(), v);
  }
  static constexpr bool kFourAtOnce = true;
  uint32_t shade(glm::vec3 b, float) const { return pack_rgb(color.at(persp.weights(b))); }
  i4 shade4(const Vec3<f4>& b) const { return pack_rgb(color.at(persp.weights(b))); }
};

// Phong: light every pixel with the interpolated, renormalised normal. Albedo is
// the material's, or the model's vertex colours when it has them.
struct PhongSurface {
  const Frame& f;
  Perspective persp;
  CornerLanes pos, nrm, albedo;
  explicit PhongSurface(const Frame& fr) : f(fr) {}
  void triangle(const uint32_t* v, uint32_t) {
    persp.load(f, v);
    pos.load(f.position.data(), v);
    load_normals(f, v, nrm);
    if (f.color.empty()) albedo.fill(f.material.albedo);
    else albedo.load(f.color.data(), v);
  }
  Surface at(glm::vec3 b) const {
    glm::vec3 l = persp.weights(b);
    return {pos.at(l), normalize_xyz(nrm.at(l)), albedo.at(l)};
  }
  // at() for four pixels, a pixel a lane.
  static constexpr bool kFourAtOnce = true;
  void at(const Vec3<f4>& b, Vec3<f4>& point, Vec3<f4>& normal, Vec3<f4>& color) const {
    const Vec3<f4> l = persp.weights(b);
    point = pos.at(l);
    const Vec3<f4> n = nrm.at(l);
    normal = n * (splat<f4>(1.0f) / sqrt_lanes(dot(n, n)));  // normalize_xyz's operations
    color = albedo.at(l);
  }
};
using PhongShader = LitPerPixel<PhongSurface>;

// Textured: the texel at the interpolated uv, times the Gouraud-lit intensity
// (white light, lit per vertex by the view stage).
struct TexturedShader : ShaderBase {
  const Frame& f;
  Perspective persp;
  CornerLanes light;
  Corner2 uv;
  explicit TexturedShader(const Frame& fr) : f(fr) {}
  void triangle(const uint32_t* v, uint32_t) {
    persp.load(f, v);
    if (f.color.empty()) light.fill(glm::vec3(1.0f));
    else light.load(f.color.data(), v);
    if (f.texture) uv.load(f.uv.data(), v, f.texture->wrap == Wrap::Repeat);
  }
  uint32_t shade(glm::vec3 b, float) const {
    glm::vec3 l = persp.weights(b);
    const f4 texel = f.texture ? sample_lanes(*f.texture, uv.at(l)) : splat<f4>(1.0f);
    return pack_rgb(texel * light.at(l));
  }
};

// How far one height-map unit per texel tilts the normal: a step of 0.25 between
// neighbouring texels turns it by about 27 degrees.
constexpr float kBumpScale = 2.0f;

// Bump: per-pixel Phong with the normal tilted by the height map's slope. Lift the
// surface by h(u, v) along n; to first order its normal becomes
//   n' = n - dh/du * t - dh/dv * b      (scaled by kBumpScale)
// with t the direction of +u (the tangent stream) and b the direction of +v. b is
// cross(n, t) or its opposite: a uv layout can be mirrored (v down the image, or
// a texture flipped onto the mesh), so each triangle works out which way +v runs.
struct BumpSurface {
  static constexpr bool kFourAtOnce = false;
  const Frame& f;
  Perspective persp;
  Corner3 pos, nrm, tan;
  Corner2 uv;
  bool bumpy = false;
  float handedness = 1;  // b = handedness * cross(n, t)
  explicit BumpSurface(const Frame& fr) : f(fr) {}
  void triangle(const uint32_t* v, uint32_t) {
    persp.load(f, v);
    pos.load(f.position.data(), v);
    load_normals(f, v, nrm);
    if (f.texture) uv.load(f.uv.data(), v, f.texture->wrap == Wrap::Repeat);
    bumpy = f.texture && f.heightMap && !f.tangent.empty();
    if (!bumpy) return;
    tan.load(f.tangent.data(), v);
    // On the triangle P is affine in (u, v): with edges e1, e2 and their uv steps
    // d1, d2, dP/dv = (e2 * d1.u - e1 * d2.u) / det(d1, d2). Only its side matters.
    glm::vec3 e1 = pos.a[1] - pos.a[0], e2 = pos.a[2] - pos.a[0];
    glm::vec2 d1 = uv.a[1] - uv.a[0], d2 = uv.a[2] - uv.a[0];
    glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) * (d1.x * d2.y - d2.x * d1.y);
    handedness = glm::dot(glm::cross(nrm.a[0], tan.a[0]), dPdv) < 0 ? -1.0f : 1.0f;
  }
  Surface at(glm::vec3 b) const {
    glm::vec3 l = persp.weights(b);
    glm::vec3 n = glm::normalize(nrm.at(l));
    glm::vec2 st = f.texture ? uv.at(l) : glm::vec2(0.0f);
    if (bumpy) {
      glm::vec3 t = tan.at(l);
      t = t - n * glm::dot(n, t);  // Gram-Schmidt: interpolation bent t off the surface
      float t2 = glm::dot(t, t);
      if (t2 > 0) {
        t *= 1.0f / glm::sqrt(t2);
        glm::vec2 g = height_gradient(f.heightMap, *f.texture, st);
        n = glm::normalize(n - kBumpScale * (g.x * t + g.y * handedness * glm::cross(n, t)));
      }
    }
    return {xyz_lanes(pos.at(l)), xyz_lanes(n),
            f.texture ? sample_lanes(*f.texture, st) : xyz_lanes(f.material.albedo)};
  }
};
using BumpShader = LitPerPixel<BumpSurface>;

// Debug view: the z-buffer's value as a grey level, near bright (white at the near
// plane). Window depth is what the z-buffer compares; under perspective it is
// 1/w-like, so it crowds towards the far plane's end (dark) unless near and far hug
// the scene.
struct DepthView : ShaderBase {
  bool reversed;
  explicit DepthView(const Frame& f) : reversed(f.target.reversed) {}
  void triangle(const uint32_t*, uint32_t) {}
  uint32_t shade(glm::vec3, float z) const { return pack_rgb(glm::vec3(reversed ? z : 1.0f - z)); }
};

// Debug view: the view-space unit normal as a colour, n * 0.5 + 0.5.
struct NormalsView : ShaderBase {
  const Frame& f;
  Perspective persp;
  Corner3 nrm;
  explicit NormalsView(const Frame& fr) : f(fr) {}
  void triangle(const uint32_t* v, uint32_t) {
    persp.load(f, v);
    load_normals(f, v, nrm);
  }
  uint32_t shade(glm::vec3 b, float) const { return pack_rgb(glm::normalize(nrm.at(persp.weights(b))) * 0.5f + 0.5f); }
};

// Debug view: each triangle in its own colour, hashed from its number in the
// list (an integer mix, so neighbours 0, 1, 2... land far apart).
inline uint32_t hash_color(uint32_t id) {
  uint32_t h = id * 0x9e3779b1u;
  h ^= h >> 15;
  h *= 0x85ebca77u;
  h ^= h >> 13;
  return 0xff000000u | 0x303030u | (h & 0xcfcfcfu);  // keep every channel above 0x30
}

struct TrianglesView : ShaderBase {
  uint32_t c = 0;
  explicit TrianglesView(const Frame&) {}
  void triangle(const uint32_t*, uint32_t id) { c = hash_color(id); }
  uint32_t shade(glm::vec3, float) const { return c; }
};

// The depth test, strict: on equal depth the first triangle drawn keeps the pixel,
// in every run. NaN passes neither way.
inline bool nearer(const Framebuffer& t, float z, float held) { return t.reversed ? z > held : z < held; }
inline i4 nearer(const Framebuffer& t, f4 z, f4 held) { return t.reversed ? z > held : z < held; }

// One fragment at pixel p. Overdraw view: count it, no depth test (saturating, so
// a pathological pile-up cannot wrap to 0). Otherwise the depth test. Returns
// whether the fragment was written.
template <class S>
inline bool write_fragment(const Framebuffer& t, S& s, int p, float z, glm::vec3 b) {
  if constexpr (S::kCountOnly) {
    t.overdraw[p] += t.overdraw[p] != 0xffff;
    return true;
  } else {
    if (t.depth) {
      if (!nearer(t, z, t.depth[p])) return false;
      t.depth[p] = z;
    }
    if constexpr (S::kBatched) s.add(t.color, p, b);
    else t.color[p] = s.shade(b, z);
    return true;
  }
}

// The fragments of pixels p .. p + 3 where mask holds, their depth test passed,
// coloured four at a time and written (fill4 in halfspace.cpp). The fragments a
// batched shader holds are lit first, so that writes keep their order. Returns how
// many were written.
template <class S>
inline int write_fragments(const Framebuffer& t, S& s, int p, i4 mask, const Vec3<f4>& b) {
  static_assert(S::kFourAtOnce);
  if constexpr (S::kBatched) s.finish(t.color);
  i4 held;
  std::memcpy(&held, t.color + p, sizeof held);
  const i4 kept = select_lanes(mask, s.shade4(b), held);
  std::memcpy(t.color + p, &kept, sizeof kept);
  return -(mask[0] + mask[1] + mask[2] + mask[3]);
}

// Picks the shader for this frame and calls fn(shader) once; fn runs the whole
// rasterizer loop, instantiated for that shader. Wireframe draws no triangles.
template <class Fn>
void with_shader(const Frame& f, Fn&& fn) {
  if (f.target.overdraw) {
    OverdrawCount s(f);
    return fn(s);
  }
  switch (f.options->debug) {
    case Debug::Depth: {
      DepthView s(f);
      return fn(s);
    }
    case Debug::Normals: {
      NormalsView s(f);
      return fn(s);
    }
    case Debug::Triangles: {
      TrianglesView s(f);
      return fn(s);
    }
    default: break;
  }
  switch (f.options->shading) {
    case Shading::Wireframe: return;
    case Shading::Flat: {
      FlatShader s(f);
      return fn(s);
    }
    case Shading::Gouraud: {
      GouraudShader s(f);
      return fn(s);
    }
    case Shading::Phong: {
      PhongShader s(f);
      return fn(s);
    }
    case Shading::Textured: {
      TexturedShader s(f);
      return fn(s);
    }
    case Shading::Bump: {
      BumpShader s(f);
      return fn(s);
    }
  }
}

// One band's triangles with one shader, in draw order; returns the fragments written.
template <class S, class Draw>
uint64_t draw_band(const Frame& f, Band band, S& shader, Draw& draw) {
  const uint32_t* tris = f.drawTris.data();
  const uint32_t n = uint32_t(f.drawIds.size());
  uint64_t written = 0;
  for (uint32_t k = 0; k < n; ++k) written += draw(f, band, shader, tris + 3 * k, f.drawIds[k]);
  if constexpr (S::kBatched) shader.finish(f.target.color);
  return written;
}

// draw_band through a pointer no optimiser can see through, so that each shader's
// loop stays a function of its own in the WebAssembly module. The module's
// optimiser inlines a function with one caller whatever its size (noinline does not
// reach it), and with every shader's loop in one function the engine compiled them
// worse, and differently whenever any of them changed: Gouraud's raster stage ran
// 40% slower in Node after a change to the textured shader alone.
template <class S, class Draw>
uint64_t draw_band_apart(const Frame& f, Band band, S& shader, Draw& draw) {
  static uint64_t (*volatile const apart)(const Frame&, Band, S&, Draw&) = draw_band<S, Draw>;
  return apart(f, band, shader, draw);
}

// A rasterizer's whole stage: draw(frame, band, shader, vertices, id) for every
// triangle in draw order, returning the fragments it wrote in the band's rows. With
// more than one thread, each draws a band of rows with a shader of its own. A pixel
// lies in one band, and every band takes the triangles in draw order, so each pixel
// meets the same fragments in the same order as on one thread, each worked out by
// the same operations (a rasterizer's values at a pixel do not depend on the row it
// starts from): the picture is the one thread's, to the bit.
// `cuts` carries where the bands were cut from one frame to the next.
template <class Draw>
void draw_triangles(Frame& f, BandCuts& cuts, Draw&& draw) {
  const Framebuffer& t = f.target;
  const int bands = std::clamp(std::min(f.options->threads, available_threads()), 1, std::max(t.height, 1));
  cuts.begin(t.height, bands);
  uint64_t written[kMaxThreads] = {};
  double ms[kMaxThreads] = {};
  auto part = [&](int i) {
    const double start = now_ms();
    const Band band = cuts.band(i);
    with_shader(f, [&](auto& shader) { written[i] = draw_band_apart(f, band, shader, draw); });
    ms[i] = now_ms() - start;
  };
  frame_team().run(bands, part);
  if (bands > 1) cuts.learn(ms);
  for (int i = 0; i < bands; ++i) f.pixelsWritten += written[i];
  f.threads = bands;
}

}  // namespace raster
}  // namespace easel
