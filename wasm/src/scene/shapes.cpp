// Generated shapes. Each fits in the cube [-1, 1]^3, centred on the origin, y up.
// Flat faces get vertices of their own, so that edges stay sharp; curved surfaces
// share vertices and carry the surface's exact normal.
#include "scene/shapes.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include <glm/glm.hpp>

namespace easel {

namespace {

constexpr float kTwoPi = 6.28318530718f;

uint32_t add_vertex(Mesh& m, glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  m.positions.insert(m.positions.end(), {p.x, p.y, p.z});
  m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
  m.uvs.insert(m.uvs.end(), {uv.x, uv.y});
  return uint32_t(m.vertexCount() - 1);
}

void add_triangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }

// ---- Flat faces ---------------------------------------------------------------

// A flat convex polygon, its corners counter-clockwise seen from outside; the
// normal follows from that order: (b - a) x (c - a).
void add_face(Mesh& m, std::initializer_list<glm::vec3> corners, std::initializer_list<glm::vec2> uvs) {
  const glm::vec3* p = corners.begin();
  const glm::vec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
  const uint32_t first = uint32_t(m.vertexCount());
  const glm::vec2* uv = uvs.begin();
  for (size_t k = 0; k < corners.size(); ++k) add_vertex(m, p[k], n, uv[k]);
  for (uint32_t k = 2; k < corners.size(); ++k) add_triangle(m, first, first + k - 1, first + k);
}

// A regular tetrahedron standing on its base, its corners on the unit sphere.
Mesh tetrahedron(int) {
  const float r = std::sqrt(8.0f) / 3, y = -1.0f / 3, s = r * std::sqrt(3.0f) / 2;
  const glm::vec3 top(0, 1, 0), front(0, y, r), right(s, y, -r / 2), left(-s, y, -r / 2);
  const auto uv = {glm::vec2(0.5f, 1), glm::vec2(0, 0), glm::vec2(1, 0)};
  Mesh m;
  add_face(m, {top, front, right}, uv);
  add_face(m, {top, right, left}, uv);
  add_face(m, {top, left, front}, uv);
  add_face(m, {front, left, right}, uv);
  return m;
}

// The cube [-1, 1]^3. Each face has outward normal n and in-plane axes s and
// t = n x s, so that s x t = n: its corners n - s - t, n + s - t, n + s + t,
// n - s + t then run counter-clockwise seen from outside.
Mesh cube(int) {
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const glm::vec3 faces[6][2] = {{x, -z}, {-x, z}, {y, x}, {-y, x}, {z, x}, {-z, -x}};
  Mesh m;
  for (const auto& f : faces) {
    const glm::vec3 n = f[0], s = f[1], t = glm::cross(n, s);
    add_face(m, {n - s - t, n + s - t, n + s + t, n - s + t},
             {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)});
  }
  return m;
}

// ---- Surfaces of revolution ---------------------------------------------------

// A profile is a curve in the (radius, height) half-plane, with the curve's unit
// normal there. Turning it about the y axis sweeps a surface. The normal must lie
// to the right of the direction of travel, (dy, -dr), for the surface to face out.
struct ProfilePoint {
  float r, y;    // radius and height
  float nr, ny;  // the normal in the same plane
};

// Sweeps profile(t), t in [0, 1], once about the y axis: `segments` steps around,
// `rings` steps along the profile. Vertex (i, j) sits at angle 2 pi i / segments on
// profile(j / rings), with uv = (i / segments, j / rings). The first and last columns
// meet at the seam, with the same position but different u.
// Where the profile touches the axis (r = 0: a pole or an apex) the ring shrinks to a
// point: there each quad is a single triangle, and the ring holds one vertex per
// quad, at the quad's middle angle, so that the normal there is the mean one.
template <class Profile>
void revolve(Mesh& m, int segments, int rings, Profile profile) {
  std::vector<uint32_t> rowStart(rings + 1);
  std::vector<bool> pole(rings + 1);
  for (int j = 0; j <= rings; ++j) {
    const float v = float(j) / rings;
    const ProfilePoint q = profile(v);
    pole[j] = std::abs(q.r) < 1e-6f;
    rowStart[j] = uint32_t(m.vertexCount());
    const float shift = pole[j] ? 0.5f : 0.0f;
    for (int i = 0; i < segments + (pole[j] ? 0 : 1); ++i) {
      const float u = (i + shift) / segments;
      // The angle from i modulo segments, so that the seam's two columns are bit-identical.
      const float a = kTwoPi * ((i % segments) + shift) / segments, c = std::cos(a), s = -std::sin(a);
      const float r = pole[j] ? 0.0f : q.r;
      add_vertex(m, {r * c, q.y, r * s}, glm::normalize(glm::vec3(q.nr * c, q.ny, q.nr * s)), {u, v});
    }
  }
  // On a pole row, every column of quad i is the row's vertex i.
  auto at = [&](int i, int j, int quad) { return rowStart[j] + uint32_t(pole[j] ? quad : i); };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = at(i, j, i), b = at(i + 1, j, i), c = at(i + 1, j + 1, i), d = at(i, j + 1, i);
      if (a != b) add_triangle(m, a, b, c);
      if (c != d) add_triangle(m, a, c, d);
    }
}

// A flat disc of radius 1 at height y, facing up (+1) or down (-1), swept from the
// rim inward when it faces up and from the centre outward when it faces down.
void add_cap(Mesh& m, int segments, float y, float facing) {
  revolve(m, segments, 1, [=](float t) { return ProfilePoint{facing > 0 ? 1 - t : t, y, 0, facing}; });
}

int segments_for(int tessellation) { return tessellation == 0 ? 32 : std::max(tessellation, 3); }

// Radius 1. Latitude runs from the south pole (t = 0) to the north pole (t = 1).
Mesh sphere(int tessellation) {
  const int segments = segments_for(tessellation);
  Mesh m;
  revolve(m, segments, std::max(segments / 2, 2), [](float t) {
    const float phi = kTwoPi / 2 * (t - 0.5f);  // latitude
    return ProfilePoint{std::cos(phi), std::sin(phi), std::cos(phi), std::sin(phi)};
  });
  return m;
}

// Radius 1, from y = -1 to 1, with its two caps.
Mesh cylinder(int tessellation) {
  const int segments = segments_for(tessellation);
  Mesh m;
  revolve(m, segments, 1, [](float t) { return ProfilePoint{1, 2 * t - 1, 1, 0}; });
  add_cap(m, segments, 1, +1);
  add_cap(m, segments, -1, -1);
  return m;
}

// Base radius 1 at y = -1, apex at y = 1. The slant rises 2 for every 1 it moves in,
// so its normal is (2, 1) / sqrt 5 in the (radius, height) plane.
Mesh cone(int tessellation) {
  const int segments = segments_for(tessellation);
  const float k = 1 / std::sqrt(5.0f);
  Mesh m;
  revolve(m, segments, 1, [=](float t) { return ProfilePoint{1 - t, 2 * t - 1, 2 * k, k}; });
  add_cap(m, segments, -1, -1);
  return m;
}

// A ring of radius 0.7 around y, its tube of radius 0.3: the tube's circle is the profile.
Mesh torus(int tessellation) {
  const int segments = segments_for(tessellation);
  const float R = 0.7f, a = 0.3f;
  Mesh m;
  revolve(m, segments, std::max(segments / 2, 3), [=](float t) {
    const float phi = kTwoPi * t;  // around the tube, starting outermost, going up
    return ProfilePoint{R + a * std::cos(phi), a * std::sin(phi), std::cos(phi), std::sin(phi)};
  });
  return m;
}

Mesh teapot(int tessellation) { return make_teapot(tessellation); }

}  // namespace

bool make_shape(const std::string& name, int tessellation, Mesh& out) {
  static const struct {
    const char* name;
    Mesh (*make)(int);
  } kShapes[] = {{"tetrahedron", tetrahedron}, {"cube", cube},   {"cylinder", cylinder}, {"cone", cone},
                 {"sphere", sphere},           {"torus", torus}, {"teapot", teapot}};
  for (const auto& shape : kShapes)
    if (name == shape.name) {
      out = shape.make(tessellation);
      return true;
    }
  return false;
}

}  // namespace easel
