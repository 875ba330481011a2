// The pixel inspector (inspect.h). After a frame, it walks the draw list in draw
// order and tests every triangle against the one pixel centre with the rasterizer's
// own integer edge functions and fill rule (raster/edges.h), works out each covering
// triangle's depth as the rasterizer does, and replays the depth test in order. The
// winner's interpolation and shading run through the raster stage's own shaders
// (raster/fragment.h), so every number is the one the frame produced: the shader's
// colour is the pixel's. Nothing here runs during a frame; it costs one test per
// drawn triangle, and one per culled list triangle.
#include "pipeline/inspect.h"

#include <algorithm>
#include <vector>

#include "pipeline/json.h"
#include "pipeline/lighting.h"
#include "pipeline/raster/edges.h"
#include "pipeline/raster/fragment.h"
#include "scene/scene.h"

namespace easel {

namespace {

using raster::Corners;
using raster::Edge;

const char* const kShadings[] = {"wireframe", "flat", "gouraud", "phong", "textured", "bump"};
const char* const kPlanes[] = {"near", "far", "left", "right", "bottom", "top"};
constexpr uint32_t kGuardShift = 8;  // screen.cpp's outcodes: bits 8-13 are the guard band's

// A drawn triangle tested against the pixel centre.
struct Test {
  uint32_t draw = 0;
  const uint32_t* v = nullptr;
  Corners c;
  bool positive = false;  // the winding (edges.h)
  int64_t size = 0;       // |twice the area|
  Edge e[3];
  bool onOrInside = false;  // every edge function >= 0: the closed triangle holds the centre
  bool covered = false;     // and the fill rule lets it in
};

Test test_triangle(const Frame& f, uint32_t draw, int64_t px, int64_t py) {
  Test t;
  t.draw = draw;
  t.v = f.drawTris.data() + 3 * draw;
  t.c = raster::load_corners(f, t.v);
  const int64_t area = raster::twice_area(t.c);
  if (area == 0) return t;  // not drawn
  t.positive = area > 0;
  t.size = t.positive ? area : -area;
  raster::make_edges(t.c, t.positive, px, py, t.e);
  t.onOrInside = true;
  for (const Edge& e : t.e) t.onOrInside &= e.w - e.bias >= 0;
  t.covered = (t.e[0].w | t.e[1].w | t.e[2].w) >= 0;
  return t;
}

// The barycentrics the rasterizer blends with, and its depth, at the centre.
glm::vec3 barycentrics(const Test& t) {
  const float invArea = 1.0f / float(t.size);
  return glm::vec3(float(t.e[0].w - t.e[0].bias), float(t.e[1].w - t.e[1].bias), float(t.e[2].w - t.e[2].bias)) *
         invArea;
}
float depth_at(const Frame& f, const Test& t) {
  return raster::plane_depth(f, t.v, t.size).at(double(t.e[1].w - t.e[1].bias), double(t.e[2].w - t.e[2].bias));
}

uint32_t object_of(const Frame& f, uint32_t triangle) {
  const uint32_t vertex = f.list->indices[3 * triangle];
  const auto& objects = f.list->objects;
  for (uint32_t i = 0; i < objects.size(); ++i)
    if (vertex < objects[i].firstVertex + objects[i].vertexCount) return i;
  return 0;
}

void triangle_names(Json& j, const Frame& f, uint32_t draw) {
  const uint32_t id = f.drawIds[draw];
  j.key("draw").integer(draw).key("triangle").integer(id).key("object").integer(object_of(f, id));
}

// ---- coverage ----------------------------------------------------------------

// What happened to each covering triangle, in draw order: the depth test replayed
// from the cleared value, in the frame's depth form (nearer is less, or greater
// when reversed), strictly, as write_fragment tests it.
struct Outcome {
  const char* what = "won";
  float depth = 0, held = 0;  // its depth, and the depth held when it was tested
  int by = -1;                // the draw number that beat it
};

std::vector<Outcome> replay_depth(const Frame& f, const std::vector<Test>& tests, int& winner) {
  const Framebuffer& target = f.target;
  std::vector<Outcome> out(tests.size());
  float held = target.reversed ? 0.0f : 1.0f;
  winner = -1;
  for (size_t i = 0; i < tests.size(); ++i) {
    Outcome& o = out[i];
    o.depth = depth_at(f, tests[i]);
    o.held = held;
    if (!tests[i].covered) {
      o.what = "left out by the top-left rule";
      continue;
    }
    if (target.depth && !raster::nearer(target, o.depth, held)) {
      o.what = "failed the depth test";
      o.by = winner >= 0 ? int(tests[winner].draw) : -1;
      continue;
    }
    if (winner >= 0) out[winner].what = "drawn over", out[winner].by = int(tests[i].draw);
    winner = int(i);
    held = o.depth;
  }
  return out;
}

// A student's screen stage leaves the reference's outcodes unwritten.
bool has_outcodes(const Frame& f) { return f.outcodes.size() >= f.list->vertexCount(); }

// List triangles the view stage culled whose area covers the centre. Only those
// with every corner in front of the eye and inside the guard band have screen
// positions the raster could use; the rest are not tested.
void culled_triangles(Json& j, const Frame& f, int64_t px, int64_t py) {
  const uint32_t T = f.list->triangleCount();
  std::vector<bool> kept(T, false);
  for (uint32_t t : f.visible) kept[t] = true;
  const uint32_t* idx = f.list->indices.data();
  j.key("culled");
  if (!has_outcodes(f)) {
    j.null();
    return;
  }
  j.array();
  for (uint32_t t = 0; t < T; ++t) {
    const uint32_t* v = idx + 3 * t;
    if (kept[t] || ((f.outcodes[v[0]] | f.outcodes[v[1]] | f.outcodes[v[2]]) & (0x3fu << kGuardShift | 1u))) continue;
    const Corners c = raster::load_corners(f, v);
    const int64_t area = raster::twice_area(c);
    if (area == 0) continue;
    Edge e[3];
    raster::make_edges(c, area > 0, px, py, e);
    if ((e[0].w | e[1].w | e[2].w) < 0) continue;
    j.object().key("triangle").integer(t).key("object").integer(object_of(f, t)).end();
  }
  j.end();
}

void coverage(Json& j, const Frame& f, const std::vector<Test>& tests, const std::vector<Outcome>& outcomes, int winner,
              int64_t px, int64_t py) {
  j.key("coverage").object().key("winner");
  if (winner < 0) j.null();
  else triangle_names(j.object(), f, tests[winner].draw), j.end();
  j.key("candidates").array();
  for (size_t i = 0; i < tests.size(); ++i) {
    const Outcome& o = outcomes[i];
    triangle_names(j.object(), f, tests[i].draw);
    j.key("outcome").text(o.what).key("depth").number(o.depth).key("heldDepth").number(o.held).key("by");
    if (o.by < 0) j.null();
    else j.integer(o.by);
    j.end();
  }
  j.end();
  culled_triangles(j, f, px, py);
  j.end();
}

// ---- the winner's edges and corners -------------------------------------------

// The vertex streams, as the frame and the list hold them.
struct VertexStream {
  const char* name;
  size_t width;
  Stream<float> Frame::*frame;
  Stream<float> TriangleList::*list;
};
const VertexStream kVertexStreams[] = {
    {"position", 3, &Frame::position, &TriangleList::positions}, {"normal", 3, &Frame::normal, &TriangleList::normals},
    {"color", 3, &Frame::color, &TriangleList::colors},          {"uv", 2, &Frame::uv, &TriangleList::uvs},
    {"tangent", 3, &Frame::tangent, &TriangleList::tangents},
};

// The fill rule's word on an edge whose function is 0 at the centre.
const char* edge_decision(const Test& t, int i) {
  const int64_t value = t.e[i].w - t.e[i].bias;
  if (value > 0) return "inside";
  if (value < 0) return "outside";
  const int a = raster::edge_start(t.positive, i), b = raster::edge_end(t.positive, i);
  if (raster::top_edge(t.c.x[a], t.c.y[a], t.c.x[b], t.c.y[b])) return "on the edge: a top edge, covered";
  if (raster::left_edge(t.c.y[a], t.c.y[b])) return "on the edge: a left edge, covered";
  return "on the edge: neither top nor left, not covered";
}

void edges(Json& j, const Test& t) {
  j.key("twiceArea").integer(t.size).key("winding").text(t.positive ? "clockwise" : "counter-clockwise");
  j.key("edges").array();
  for (int i = 0; i < 3; ++i)
    j.object()
        .key("edge")
        .integer(i)
        .key("from")
        .integer(raster::edge_start(t.positive, i))
        .key("to")
        .integer(raster::edge_end(t.positive, i))
        .key("value")
        .integer(t.e[i].w - t.e[i].bias)
        .key("bias")
        .integer(t.e[i].bias)
        .key("decision")
        .text(edge_decision(t, i))
        .end();
  j.end();
}

void outcodes(Json& j, uint32_t code) {
  j.array();
  for (int p = 0; p < 6; ++p) {
    if (code & (1u << p)) j.text(kPlanes[p]);
    if (p > 1 && (code & (1u << (p + kGuardShift)))) j.text((std::string("guard band ") + kPlanes[p]).c_str());
  }
  j.end();
}

// The vertices clipping made in this frame, each with the two it lies between, its
// plane and its t: the screen stage run once more with recording on, on a copy of
// the frame cut back to the list's vertices in view space, so that the frame is
// left as drawn. The copy makes the frame's very screen vertices and draw list
// unless the frame's screen stage was a student's; then it has nothing to tell.
bool replay_clipping(const Frame& f, ClipRecord& made) {
  Frame copy = f;
  const size_t V = f.list->vertexCount();
  for (const VertexStream& s : kVertexStreams)
    if (!(copy.*s.frame).empty()) (copy.*s.frame).resize(s.width * V);
  stage_screen_recording(copy, made);
  return copy.drawTris == f.drawTris && copy.screenXY == f.screenXY && copy.screenZ == f.screenZ &&
         copy.screenInvW == f.screenInvW;
}

// Every vertex clipping made for list triangle `triangle`: from + t (to - from), with
// `from` inside the plane; null where the frame's clipping cannot be replayed.
void clip_vertices(Json& j, const Frame& f, uint32_t triangle) {
  ClipRecord made;
  j.key("clipVertices");
  if (!replay_clipping(f, made)) {
    j.null();
    return;
  }
  j.array();
  for (const ClipVertex& c : made.vertices) {
    if (c.triangle != triangle) continue;
    j.object().key("vertex").integer(c.vertex).key("from").integer(c.in).key("to").integer(c.out);
    j.key("plane").text(kPlanes[c.plane]).key("t").number(c.t).end();
  }
  j.end();
}

void corners(Json& j, const Frame& f, const Test& t) {
  const uint32_t V = f.list->vertexCount();
  bool clipped = false;
  j.key("corners").array();
  for (int i = 0; i < 3; ++i) {
    const uint32_t v = t.v[i];
    const bool made = v >= V;  // clipping appends its vertices after the list's
    clipped |= made;
    const glm::vec3 view = raster::load3(f.position.data(), v);
    // The screen stage's projection in float, in glm's order of operations; a
    // vertex clipping made was projected in double, from the same view position.
    const glm::vec4 clip = f.projMatrix * glm::vec4(view, 1.0f);
    j.object().key("vertex").integer(v).key("madeByClipping").boolean(made);
    j.key("view").numbers(view, 3).key("clip").numbers(clip, 4);
    j.key("screen").object();
    j.key("fixed").array().integer(t.c.x[i]).integer(t.c.y[i]).end();
    j.key("pixels").array().number(t.c.x[i] / double(kSubpixel)).number(t.c.y[i] / double(kSubpixel)).end();
    j.key("depth").number(f.screenZ[v]).key("invW").number(f.screenInvW[v]).end();
    j.key("outcodes");
    if (made || !has_outcodes(f)) j.null();
    else outcodes(j, f.outcodes[v]);
    j.end();
  }
  j.end().key("clipped").boolean(clipped);
  if (clipped) clip_vertices(j, f, f.drawIds[t.draw]);
}

// ---- the stream table ----------------------------------------------------------

// Its columns: the list as assembled, then the stages that write vertex streams
// (the raster writes none). The object and world columns are the render thread's
// to fill (worker/inspect-frame.ts): the frame no longer holds them.
enum Column { kList, kObject, kWorld, kView, kScreen, kColumns };
const char* const kColumnNames[] = {"list", "object", "world", "view", "screen"};

// A row of the table: `cell` writes the entry of column c, or null.
template <class Cell>
void table_row(Json& j, const char* stream, Cell cell) {
  j.key(stream).array();
  for (int c = 0; c < kColumns; ++c) cell(c);
  j.end();
}

// The entries vertex v holds in each vertex stream the frame carries: the list's
// own, then after the view stage the frame's (which the screen stage leaves as they
// are); a vertex clipping made has them only after the screen stage.
void vertex_stream_rows(Json& j, const Frame& f, uint32_t v, bool made) {
  const size_t V = f.list->vertexCount();
  for (const VertexStream& s : kVertexStreams) {
    const Stream<float>& frame = f.*s.frame;
    const Stream<float>& list = f.list->*s.list;
    if (frame.empty()) continue;
    const bool listed = !made && list.size() >= s.width * V;
    table_row(j, s.name, [&](int c) {
      if (c == kList && listed) j.numbers(list.data() + s.width * v, int(s.width));
      else if (c == kScreen || (c == kView && !made)) j.numbers(frame.data() + s.width * v, int(s.width));
      else j.null();
    });
  }
}

// The screen stage's own streams, which exist only after it.
void screen_stream_rows(Json& j, const Frame& f, uint32_t v, bool made) {
  const auto screen_only = [&](const char* stream, auto entry) {
    table_row(j, stream, [&](int c) {
      if (c == kScreen) entry();
      else j.null();
    });
  };
  screen_only("screenXY", [&] { j.array().integer(f.screenXY[2 * v]).integer(f.screenXY[2 * v + 1]).end(); });
  screen_only("screenZ", [&] { j.array().number(f.screenZ[v]).end(); });
  screen_only("screenInvW", [&] { j.array().number(f.screenInvW[v]).end(); });
  screen_only("outcodes", [&] {
    if (made || !has_outcodes(f)) j.null();
    else outcodes(j, f.outcodes[v]);
  });
}

// The winner's corners, stream by stream, after each stage: the data flow of the
// pipeline at one vertex.
void stream_table(Json& j, const Frame& f, const Test& t) {
  j.key("streamTable").object().key("columns").array();
  for (const char* name : kColumnNames) j.text(name);
  j.end().key("corners").array();
  for (int i = 0; i < 3; ++i) {
    const uint32_t v = t.v[i];
    const bool made = v >= f.list->vertexCount();
    j.object().key("vertex").integer(v).key("rows").object();
    vertex_stream_rows(j, f, v, made);
    screen_stream_rows(j, f, v, made);
    j.end().end();
  }
  j.end().end();
}

// ---- interpolation and shading -------------------------------------------------

void rgb_bytes(Json& j, const char* name, uint32_t packed) {
  j.key(name).array().integer(packed & 255).integer(packed >> 8 & 255).integer(packed >> 16 & 255).end();
}

// The Phong model's terms, light by light, in phong()'s float operations and order
// (lighting.h), so that each term is the one the pixel's colour was summed from.
void phong_terms(Json& j, const Frame& f, glm::vec3 p3, glm::vec3 n3, glm::vec3 albedo3) {
  const Material& m = f.material;
  const Vec3<float> p{p3.x, p3.y, p3.z}, n{n3.x, n3.y, n3.z}, albedo{albedo3.x, albedo3.y, albedo3.z};
  const Vec3<float> v = direction_or(-p, splat3<float>(0, 0, 1));
  const float ambient[3] = {m.ambient * albedo.x, m.ambient * albedo.y, m.ambient * albedo.z};
  j.key("eye").numbers(&v.x, 3).key("ambient").numbers(ambient, 3).key("exponent").number(m.shininess);
  j.key("lights").array();
  for (int i = 0; i < f.lights.count; ++i) {
    const Light& l = f.lights.light[i];
    const Vec3<float> at{l.vector.x, l.vector.y, l.vector.z};
    const Vec3<float> L = l.kind == LightKind::Directional ? at : direction_or(at - p, n);
    const float nl = dot(n, L);
    const bool lit = nl > 0 || nl != nl;
    const Vec3<float> r = (2.0f * nl) * n - L;
    const float rv = std::max(dot(r, v), 0.0f);
    const float spec = m.specular * specular_power(rv, m.shininess);
    const float diffuse = m.diffuse * nl;
    const float added[3] = {lit ? (diffuse * albedo.x + spec) * l.color.x : 0.0f,
                            lit ? (diffuse * albedo.y + spec) * l.color.y : 0.0f,
                            lit ? (diffuse * albedo.z + spec) * l.color.z : 0.0f};
    j.object().key("kind").text(l.kind == LightKind::Directional ? "directional" : "point");
    j.key("light").numbers(&L.x, 3).key("NdotL").number(nl).key("lit").boolean(lit);
    j.key("reflected").numbers(&r.x, 3).key("RdotV").number(rv);
    j.key("diffuse").number(lit ? diffuse : 0).key("specular").number(lit ? spec : 0);
    j.key("contribution").numbers(added, 3).end();
  }
  j.end();
}

template <class Surf>
uint32_t lit_per_pixel(Json& j, const Frame& f, const Test& t, glm::vec3 b) {
  Surf surf(f);
  surf.triangle(t.v, f.drawIds[t.draw]);
  const raster::Surface s = surf.at(b);
  const glm::vec3 point(s.point[0], s.point[1], s.point[2]), normal(s.normal[0], s.normal[1], s.normal[2]);
  const glm::vec3 albedo(s.albedo[0], s.albedo[1], s.albedo[2]);
  j.key("point").numbers(point, 3).key("normal").numbers(normal, 3).key("albedo").numbers(albedo, 3);
  phong_terms(j, f, point, normal, albedo);
  const glm::vec3 c = phong(point, normal, albedo, f.material, f.lights);
  j.key("color").numbers(c, 3);
  return raster::pack_rgb(c);
}

// One texel the lookup reads: where, with what weight, and its colour.
void texel(Json& j, const Texture& t, int x, int y, double weight) {
  const glm::vec3 rgb = raster::unpack_rgb(t.texels[size_t(y) * t.width + x]);
  j.object().key("texel").array().integer(x).integer(y).end();
  j.key("weight").number(weight).key("rgb").numbers(rgb, 3).end();
}

// The texture coordinate at weights l and the texels its lookup reads, found by
// texture_sample.h's own functions: the one that holds it (nearest), or the four
// around it with the bilinear weights (1 - fx)(1 - fy), fx (1 - fy), (1 - fx) fy, fx fy.
void texture_lookup(Json& j, const Frame& f, const raster::Corner2& uv, glm::vec3 l) {
  j.key("uv");
  if (!f.texture) {
    j.null();
    return;
  }
  const Texture& t = *f.texture;
  const glm::vec2 st = uv.at(l);
  j.numbers(st, 2).key("filter").text(t.filter == Filter::Nearest ? "nearest" : "bilinear").key("texels").array();
  if (t.filter == Filter::Nearest) {
    texel(j, t, raster::nearest_index(st.x, t.width, t.wrap), raster::nearest_index(st.y, t.height, t.wrap), 1);
  } else {
    const raster::Footprint q = raster::footprint(st.x, st.y, t.width, t.height, t.wrap);
    const double fx = q.fx, fy = q.fy;
    texel(j, t, q.x0, q.y0, (1 - fx) * (1 - fy));
    texel(j, t, q.x1, q.y0, fx * (1 - fy));
    texel(j, t, q.x0, q.y1, (1 - fx) * fy);
    texel(j, t, q.x1, q.y1, fx * fy);
  }
  j.end();
}

uint32_t shade(Json& j, const Frame& f, const Test& t, glm::vec3 b) {
  const Shading mode = f.options->shading;
  const uint32_t id = f.drawIds[t.draw];
  j.key("mode").text(kShadings[int(mode)]);
  switch (mode) {
    case Shading::Flat: {
      raster::FlatShader s(f);
      s.triangle(t.v, id);
      j.key("faceColor").numbers(raster::load3(f.faceColor.data(), id), 3);
      return s.shade(b, 0);
    }
    case Shading::Gouraud: {
      raster::GouraudShader s(f);
      s.triangle(t.v, id);
      j.key("cornerColors").array();
      for (const f4& c : s.color.a) j.numbers(c, 3);
      j.end().key("weights").numbers(s.persp.weights(b), 3).key("color").numbers(s.color.at(s.persp.weights(b)), 3);
      return s.shade(b, 0);
    }
    case Shading::Textured: {
      raster::TexturedShader s(f);
      s.triangle(t.v, id);
      const glm::vec3 l = s.persp.weights(b);
      texture_lookup(j, f, s.uv, l);
      j.key("light").numbers(s.light.at(l), 3);
      return s.shade(b, 0);
    }
    case Shading::Phong: return lit_per_pixel<raster::PhongSurface>(j, f, t, b);
    default: {
      raster::BumpSurface s(f);
      s.triangle(t.v, id);
      const glm::vec3 l = s.persp.weights(b);
      texture_lookup(j, f, s.uv, l);
      // The height map's slope that tilts the normal (fragment.h, BumpSurface).
      j.key("slope");
      if (s.bumpy) j.numbers(raster::height_gradient(f.heightMap, *f.texture, s.uv.at(l)), 2);
      else j.null();
      return lit_per_pixel<raster::BumpSurface>(j, f, t, b);
    }
  }
}

// The winner's edges, corners, interpolation and shading, as keys of the answer.
void winner_story(Json& j, const Frame& f, const Test& t, int pixel) {
  j.key("edges").object();
  edges(j, t);
  j.end();
  corners(j, f, t);
  stream_table(j, f, t);
  const glm::vec3 b = barycentrics(t);
  raster::Perspective persp;
  persp.load(f, t.v);
  const glm::vec3 q = b * persp.invW;
  j.key("interpolation").object().key("screen").numbers(b, 3).key("perspective").numbers(persp.weights(b), 3);
  j.key("depth").number(depth_at(f, t)).key("zbuffer");
  if (f.target.depth) j.number(f.target.depth[pixel]);
  else j.null();
  j.key("invW").number(q.x + q.y + q.z).end();
  j.key("shading").object();
  const uint32_t packed = shade(j, f, t, b);
  rgb_bytes(j, "rgb", packed);
  j.end();
}

}  // namespace

std::string inspect_pixel(const Frame& f, int x, int y) {
  const int64_t px = raster::pixel_centre(x), py = raster::pixel_centre(y);
  std::vector<Test> tests;
  for (uint32_t d = 0; d < f.drawIds.size(); ++d) {
    Test t = test_triangle(f, d, px, py);
    if (t.onOrInside) tests.push_back(t);
  }
  int winner = -1;
  const std::vector<Outcome> outcomes = replay_depth(f, tests, winner);
  const int pixel = y * f.target.width + x;
  Json j;
  j.object().key("x").integer(x).key("y").integer(y);
  rgb_bytes(j, "pixel", f.target.color[pixel]);
  j.key("depthForm").text(!f.target.depth ? "off" : f.target.reversed ? "reversed" : "standard");
  j.key("listVertices").integer(f.list->vertexCount()).key("drawn").integer(int64_t(f.drawIds.size()));
  coverage(j, f, tests, outcomes, winner, px, py);
  if (winner >= 0) winner_story(j, f, tests[winner], pixel);
  j.end();
  return j.str();
}

}  // namespace easel
