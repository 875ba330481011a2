// The reference renderer's shading, formula for formula the pipeline's, in double.
// GLM's min, max and normalize are used as the pipeline uses them, so that even a
// degenerate input (a normal that interpolates to zero) goes the same way.
#include "reference/shade.h"

#include <cmath>

#include "pipeline/raster/fragment.h"  // hash_color, kBumpScale: shared, not re-derived

namespace easel {
namespace reference {

namespace {

glm::dvec3 direction_or(const glm::dvec3& d, const glm::dvec3& otherwise) {
  const double len2 = glm::dot(d, d);
  return len2 > 0 && std::isfinite(len2) ? d / std::sqrt(len2) : otherwise;
}

glm::dvec3 unpack_rgb(uint32_t c) {
  return glm::dvec3(double(c & 0xff), double((c >> 8) & 0xff), double((c >> 16) & 0xff)) / 255.0;
}

// Repeat keeps the fractional part (exact in double, whatever the turn), clamp the
// edge; a non-number samples texel 0.
double wrap_unit(double u, Wrap wrap) {
  const double r = wrap == Wrap::Clamp ? glm::clamp(u, 0.0, 1.0) : u - std::floor(u);
  return r >= 0.0 && r <= 1.0 ? r : 0.0;
}

int wrap_index(int i, int n, Wrap wrap) {
  if (wrap == Wrap::Clamp) return i < 0 ? 0 : (i >= n ? n - 1 : i);
  return i < 0 ? i + n : (i >= n ? i - n : i);
}

struct Footprint {
  int x0, x1, y0, y1;
  double fx, fy;
};

// The four texels around uv: texel centres sit at half-integers in texel units.
Footprint footprint(glm::dvec2 uv, const Texture& t) {
  const double x = wrap_unit(uv.x, t.wrap) * t.width - 0.5, y = wrap_unit(uv.y, t.wrap) * t.height - 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const int ix = int(fx0), iy = int(fy0);
  return {wrap_index(ix, t.width, t.wrap),
          wrap_index(ix + 1, t.width, t.wrap),
          wrap_index(iy, t.height, t.wrap),
          wrap_index(iy + 1, t.height, t.wrap),
          x - fx0,
          y - fy0};
}

int nearest_index(double u, int n, Wrap wrap) { return wrap_index(int(std::floor(wrap_unit(u, wrap) * n)), n, wrap); }

uint32_t to_byte(double c) { return c > 0.0 ? (c < 1.0 ? uint32_t(c * 255.0 + 0.5) : 255u) : 0u; }

// An attribute at perspective-correct weights l.
template <class T>
T blend(const glm::dvec3& l, const T& a, const T& b, const T& c) {
  return l.x * a + l.y * b + l.z * c;
}

// Bump: Phong with the normal tilted by the height map's slope (raster/fragment.h).
glm::dvec3 bump(const Frame& f, const Vertex& A, const Vertex& B, const Vertex& C, const TriangleSetup& s,
                const glm::dvec3& l) {
  glm::dvec3 n = glm::normalize(blend(l, A.nrm, B.nrm, C.nrm));
  const glm::dvec2 st = f.texture ? blend(l, A.uv, B.uv, C.uv) : glm::dvec2(0.0);
  if (f.texture && f.heightMap) {
    glm::dvec3 t = blend(l, A.tan, B.tan, C.tan);
    t = t - n * glm::dot(n, t);  // Gram-Schmidt
    const double t2 = glm::dot(t, t);
    if (t2 > 0) {
      t /= std::sqrt(t2);
      const glm::dvec2 g = height_gradient(f.heightMap, *f.texture, st);
      n = glm::normalize(n - double(raster::kBumpScale) * (g.x * t + g.y * s.handedness * glm::cross(n, t)));
    }
  }
  const glm::dvec3 albedo = f.texture ? sample(*f.texture, st) : f.material.albedo;
  return phong(blend(l, A.pos, B.pos, C.pos), n, albedo, f);
}

}  // namespace

glm::dvec3 phong(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& albedo, const Frame& f) {
  const Material& m = f.material;
  const glm::dvec3 v = direction_or(-p, glm::dvec3(0, 0, 1));  // towards the eye
  glm::dvec3 c = m.ambient * albedo;
  for (const Light& light : f.lights) {
    const glm::dvec3 L = light.point ? direction_or(light.vector - p, n) : light.vector;
    const double nl = glm::dot(n, L);
    if (nl <= 0) continue;
    const glm::dvec3 r = 2.0 * nl * n - L;  // L mirrored about N
    const double rv = glm::max(glm::dot(r, v), 0.0);
    c += (m.diffuse * nl * albedo + m.specular * glm::pow(rv, m.shininess)) * light.color;
  }
  return glm::min(c, glm::dvec3(1.0));
}

glm::dvec3 sample(const Texture& t, glm::dvec2 uv) {
  const uint32_t* px = t.texels.data();
  if (t.filter == Filter::Nearest)
    return unpack_rgb(px[nearest_index(uv.y, t.height, t.wrap) * t.width + nearest_index(uv.x, t.width, t.wrap)]);
  const Footprint q = footprint(uv, t);
  const glm::dvec3 top = glm::mix(unpack_rgb(px[q.y0 * t.width + q.x0]), unpack_rgb(px[q.y0 * t.width + q.x1]), q.fx);
  const glm::dvec3 bot = glm::mix(unpack_rgb(px[q.y1 * t.width + q.x0]), unpack_rgb(px[q.y1 * t.width + q.x1]), q.fx);
  return glm::mix(top, bot, q.fy);
}

// The slope of the bilinear patch through the four heights around uv.
glm::dvec2 height_gradient(const float* h, const Texture& t, glm::dvec2 uv) {
  const Footprint q = footprint(uv, t);
  const double h00 = h[q.y0 * t.width + q.x0], h10 = h[q.y0 * t.width + q.x1];
  const double h01 = h[q.y1 * t.width + q.x0], h11 = h[q.y1 * t.width + q.x1];
  return glm::dvec2(glm::mix(h10 - h00, h11 - h01, q.fy), glm::mix(h01 - h00, h11 - h10, q.fx));
}

uint32_t pack_rgb(const glm::dvec3& c) {
  return 0xff000000u | to_byte(c.x) | (to_byte(c.y) << 8) | (to_byte(c.z) << 16);
}

glm::dvec3 perspective_weights(const Frame& f, const uint32_t* v, const glm::dvec3& b) {
  const glm::dvec3 q = b * glm::dvec3(f.vertices[v[0]].invW, f.vertices[v[1]].invW, f.vertices[v[2]].invW);
  return q / (q.x + q.y + q.z);
}

// On the triangle the surface point is affine in (u, v); the side dP/dv points to
// tells which way +v runs against cross(n, t) (raster/fragment.h, BumpShader).
TriangleSetup setup_triangle(const Frame& f, const uint32_t* v) {
  TriangleSetup s;
  if (f.options.shading != Shading::Bump || !f.texture || !f.heightMap) return s;
  const Vertex &A = f.vertices[v[0]], &B = f.vertices[v[1]], &C = f.vertices[v[2]];
  const glm::dvec3 e1 = B.pos - A.pos, e2 = C.pos - A.pos;
  const glm::dvec2 d1 = B.uv - A.uv, d2 = C.uv - A.uv;
  const glm::dvec3 dPdv = (e2 * d1.x - e1 * d2.x) * (d1.x * d2.y - d2.x * d1.y);
  s.handedness = glm::dot(glm::cross(A.nrm, A.tan), dPdv) < 0 ? -1.0 : 1.0;
  return s;
}

uint32_t shade(const Frame& f, const uint32_t* v, uint32_t id, const TriangleSetup& s, const glm::dvec3& b, double z) {
  const Vertex &A = f.vertices[v[0]], &B = f.vertices[v[1]], &C = f.vertices[v[2]];
  const glm::dvec3 l = perspective_weights(f, v, b);
  switch (f.options.debug) {
    case Debug::Depth: return pack_rgb(glm::dvec3(1.0 - z));
    case Debug::Normals: return pack_rgb(glm::normalize(blend(l, A.nrm, B.nrm, C.nrm)) * 0.5 + 0.5);
    case Debug::Triangles: return raster::hash_color(id);
    default: break;
  }
  switch (f.options.shading) {
    case Shading::Flat: return pack_rgb(f.faceColor[id]);
    case Shading::Gouraud: return pack_rgb(blend(l, A.col, B.col, C.col));
    case Shading::Phong: {
      const glm::dvec3 albedo = f.modelColors ? blend(l, A.col, B.col, C.col) : f.material.albedo;
      return pack_rgb(phong(blend(l, A.pos, B.pos, C.pos), glm::normalize(blend(l, A.nrm, B.nrm, C.nrm)), albedo, f));
    }
    case Shading::Textured: {
      const glm::dvec3 texel = f.texture ? sample(*f.texture, blend(l, A.uv, B.uv, C.uv)) : glm::dvec3(1.0);
      return pack_rgb(texel * blend(l, A.col, B.col, C.col));
    }
    case Shading::Bump: return pack_rgb(bump(f, A, B, C, s, l));
    default: return 0;  // wireframe is not drawn by the reference
  }
}

}  // namespace reference
}  // namespace easel
