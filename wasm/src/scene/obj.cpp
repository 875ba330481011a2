// Wavefront OBJ: "v x y z", "vt u v", "vn x y z" and "f" lines, polygons cut into
// triangles by ear clipping (triangulate.h). Every other statement (o, g, s, usemtl,
// mtllib, l, p, comments) is read past.
//
// OBJ numbers positions, texture coordinates and normals separately, and a face
// corner names one of each ("7/3/5"). The mesh has one index per vertex, so each
// distinct (v, vt, vn) triple becomes one vertex; a file with positions only maps
// its vertices 1:1, keeping the file's numbering.
//
// A stream is kept only if the whole file gives it. If some face corners lack
// vt (or vn), the mesh has no uvs (or normals): filling in a made-up value would
// texture or light those faces wrongly, while a missing normal stream is simply
// recomputed by the pipeline. Vertex colours ("v x y z r g b", r g b in 0..1)
// likewise count only if every vertex has them. A corner that names a vt or vn the
// file does not define lacks it the same way, and the load warns, naming the first
// such line (as tinyobjloader and three.js's OBJLoader do); a position that is not
// defined refuses the file.
#include <string>
#include <vector>

#include "scene/formats.h"
#include "scene/parse.h"
#include "scene/triangulate.h"

namespace easel {
namespace {

using text::Number;

constexpr uint32_t kAbsent = ~0u;

// The file's own lists, before its corners become mesh vertices.
struct ObjLists {
  std::vector<float> positions, colors, uvs, normals;
  std::vector<uint32_t> corners;  // (v, vt, vn) per triangle corner, 0-based, kAbsent if not given
  size_t face_corners = 0, with_uv = 0, with_normal = 0;
  std::string undefined_uv, undefined_normal;  // the first corner naming one the file lacks
};

class ObjReader {
 public:
  ObjReader(ObjLists& lists, LoadError& error) : d_(lists), error_(error) {}

  bool read(const char* text, size_t size) {
    text::Lines lines(text, text + size);
    for (std::string_view line; lines.next(line);) {
      line_ = lines.number();
      text::Tokens tokens(line);
      const std::string_view key = tokens.next();
      const bool ok = key == "v"    ? vertex(tokens)
                      : key == "vt" ? texcoord(tokens)
                      : key == "vn" ? normal(tokens)
                      : key == "f"  ? face(tokens)
                                    : true;
      if (!ok) return false;
    }
    if (d_.corners.empty()) return fail_file("the file has no faces ('f' lines), so no triangles");
    return true;
  }

  // What the reader passed over, one line each.
  void warnings(std::vector<std::string>& out) const {
    if (!d_.undefined_uv.empty()) out.push_back(d_.undefined_uv + "; the model has no texture coordinates");
    if (!d_.undefined_normal.empty())
      out.push_back(d_.undefined_normal + "; its normals are computed from the faces instead");
  }

 private:
  bool fail(const std::string& why) {
    error_.message = "OBJ line " + std::to_string(line_) + ": " + why;
    return false;
  }
  bool fail_file(const std::string& why) {
    error_.message = "OBJ: " + why;
    return false;
  }

  // Reads the rest of the line as numbers, at most `max` of them.
  bool numbers(text::Tokens& tokens, float* out, int max, int& n) {
    for (n = 0; !tokens.done(); ++n) {
      if (n == max) return fail("more numbers than expected (at most " + std::to_string(max) + ")");
      const std::string_view token = tokens.next();
      double v;
      const Number status = text::parse_real(token, v);
      if (status != Number::ok) return fail(text::describe(status, token));
      if (!to_float(v, out[n])) return fail("too large for a 32-bit float (" + text::quoted(token) + ")");
    }
    return true;
  }

  bool vertex(text::Tokens& tokens) {
    float v[6];
    int n;
    if (!numbers(tokens, v, 6, n)) return false;
    if (n != 3 && n != 4 && n != 6)
      return fail("a vertex is x y z, x y z w or x y z r g b (found " + std::to_string(n) + " numbers)");
    if (d_.positions.size() / 3 == kMaxVertices) return fail(limit("vertices", kMaxVertices));
    d_.positions.insert(d_.positions.end(), v, v + 3);  // w, the weight of rational curves, has no use here
    if (n == 6) {
      for (int i = 3; i < 6; ++i)
        if (!(v[i] >= 0 && v[i] <= 1)) return fail("colour " + text::shown(v[i]) + " is outside 0..1");
      d_.colors.insert(d_.colors.end(), v + 3, v + 6);
    }
    return true;
  }

  bool texcoord(text::Tokens& tokens) {
    float t[3] = {0, 0, 0};  // "vt u [v [w]]": v defaults to 0; w (3D textures) is dropped
    int n;
    if (!numbers(tokens, t, 3, n)) return false;
    if (n == 0) return fail("a texture coordinate needs at least u");
    if (d_.uvs.size() / 2 == kMaxVertices) return fail(limit("texture coordinates", kMaxVertices));
    d_.uvs.insert(d_.uvs.end(), t, t + 2);
    return true;
  }

  bool normal(text::Tokens& tokens) {
    float v[3];
    int n;
    if (!numbers(tokens, v, 3, n)) return false;
    if (n != 3) return fail("a normal needs x y z (found " + std::to_string(n) + " numbers)");
    if (d_.normals.size() / 3 == kMaxVertices) return fail(limit("normals", kMaxVertices));
    d_.normals.insert(d_.normals.end(), v, v + 3);
    return true;
  }

  // A polygon of n corners becomes its n - 2 triangles.
  bool face(text::Tokens& tokens) {
    face_.clear();
    points_.clear();
    for (uint32_t c[3]; !tokens.done();) {
      if (!corner(tokens.next(), c)) return false;
      d_.with_uv += c[1] != kAbsent;
      d_.with_normal += c[2] != kAbsent;
      face_.insert(face_.end(), c, c + 3);
      points_.insert(points_.end(), &d_.positions[3 * c[0]], &d_.positions[3 * c[0]] + 3);
    }
    const size_t n = face_.size() / 3;
    if (n < 3) return fail("a face needs at least 3 vertices (found " + std::to_string(n) + ")");
    if (d_.corners.size() / 9 + (n - 2) > kMaxTriangles) return fail(limit("triangles", kMaxTriangles));
    triangles_.clear();
    triangulator_.triangulate(points_.data(), n, triangles_);
    for (uint32_t t : triangles_) d_.corners.insert(d_.corners.end(), &face_[3 * t], &face_[3 * t] + 3);
    d_.face_corners += n;
    return true;
  }

  // "v", "v/vt", "v//vn" or "v/vt/vn".
  bool corner(std::string_view token, uint32_t out[3]) {
    std::string_view field[3];
    size_t fields = 0;
    for (size_t start = 0;;) {
      if (fields == 3) return bad_corner(token);
      const size_t slash = token.find('/', start);
      field[fields++] = token.substr(start, slash - start);  // npos - start: to the end
      if (slash == std::string_view::npos) break;
      start = slash + 1;
    }
    // vt may be left empty only when vn follows ("v//vn").
    if (field[0].empty() || (fields == 2 && field[1].empty()) || (fields == 3 && field[2].empty()))
      return bad_corner(token);
    out[1] = out[2] = kAbsent;
    return index(token, field[0], d_.positions.size() / 3, "face index", "vertices", out[0]) &&
           (field[1].empty() || index(token, field[1], d_.uvs.size() / 2, "texture coordinate index",
                                      "texture coordinates", out[1], &d_.undefined_uv)) &&
           (field[2].empty() ||
            index(token, field[2], d_.normals.size() / 3, "normal index", "normals", out[2], &d_.undefined_normal));
  }

  bool bad_corner(std::string_view token) {
    return fail("bad face vertex " + text::quoted(token) + " (expected v, v/vt, v//vn or v/vt/vn)");
  }

  // An index counts from 1, or back from the last one defined when negative.
  // Only what earlier lines defined can be named, as every OBJ writer does it.
  // Out of range, an index refuses the file, unless `undefined` is given (for vt
  // and vn): then the corner lacks that attribute, and the first such line is kept
  // there for the warning.
  bool index(std::string_view token, std::string_view field, size_t count, const char* what, const char* things,
             uint32_t& out, std::string* undefined = nullptr) {
    int64_t i = 0;
    const Number status = text::parse_integer(field, i);
    if (status != Number::ok && status != Number::out_of_range) return bad_corner(token);
    const int64_t n = int64_t(count);
    if (status == Number::ok && i > 0 && i <= n) {
      out = uint32_t(i - 1);
      return true;
    }
    if (status == Number::ok && i < 0 && -i <= n) {
      out = uint32_t(n + i);
      return true;
    }
    if (status == Number::ok && i == 0) return fail(std::string(what) + " 0 is invalid (OBJ counts from 1)");
    const std::string range = n == 0 ? std::string("(the file has no ") + things + " before this line)"
                                     : "(the file has " + std::to_string(n) + " " + things + " before this line: 1.." +
                                           std::to_string(n) + ", or -1..-" + std::to_string(n) + " counting back)";
    const std::string why = std::string(what) + " " + std::string(field) + " is out of range " + range;
    if (!undefined) return fail(why);
    if (undefined->empty()) *undefined = "OBJ line " + std::to_string(line_) + ": " + why;
    out = kAbsent;
    return true;
  }

  static std::string limit(const char* things, uint64_t max) {
    return "more than " + std::to_string(max) + " " + things + ", the most a model may have";
  }

  ObjLists& d_;
  LoadError& error_;
  size_t line_ = 0;
  // One face at a time, kept between faces so that they allocate only for the
  // largest: its corners' triples, their positions, its triangles as corner numbers.
  std::vector<uint32_t> face_;
  std::vector<float> points_;
  std::vector<uint32_t> triangles_;
  Triangulator triangulator_;
};

// One mesh vertex per distinct corner triple, found with an open-addressing hash
// table: a slot holds a vertex number + 1 (0 = empty), the triples sit in `keys`.
class CornerTable {
 public:
  explicit CornerTable(size_t corners) {
    size_t size = 16;
    while (size < 2 * corners) size *= 2;  // at most half full
    slots_.assign(size, 0);
  }

  uint32_t find_or_add(const uint32_t* key) {
    const size_t mask = slots_.size() - 1;
    for (size_t s = hash(key) & mask;; s = (s + 1) & mask) {
      if (slots_[s] == 0) {
        keys_.insert(keys_.end(), key, key + 3);
        slots_[s] = uint32_t(keys_.size() / 3);
        return slots_[s] - 1;
      }
      const uint32_t* k = &keys_[3 * (slots_[s] - 1)];
      if (k[0] == key[0] && k[1] == key[1] && k[2] == key[2]) return slots_[s] - 1;
    }
  }
  const std::vector<uint32_t>& keys() const { return keys_; }

 private:
  static size_t hash(const uint32_t* k) {
    return size_t((k[0] * 0x9E3779B1u) ^ (k[1] * 0x85EBCA77u) ^ (k[2] * 0xC2B2AE3Du));
  }
  std::vector<uint32_t> slots_;
  std::vector<uint32_t> keys_;
};

template <int N>
void gather(const std::vector<float>& from, uint32_t i, std::vector<float>& to) {
  to.insert(to.end(), from.begin() + N * i, from.begin() + N * (i + 1));
}

void build_mesh(ObjLists& d, Mesh& mesh) {
  const bool uvs = d.with_uv == d.face_corners, normals = d.with_normal == d.face_corners;
  const bool colors = !d.colors.empty() && d.colors.size() == d.positions.size();
  const size_t corners = d.corners.size() / 3;
  mesh.indices.resize(corners);
  if (!uvs && !normals) {  // vertices are the file's v lines, 1:1
    for (size_t c = 0; c < corners; ++c) mesh.indices[c] = d.corners[3 * c];
    mesh.positions = std::move(d.positions);
    if (colors) mesh.colors = std::move(d.colors);
    return;
  }
  CornerTable table(corners);
  for (size_t c = 0; c < corners; ++c) {
    uint32_t* key = &d.corners[3 * c];
    if (!uvs) key[1] = kAbsent;  // a stream not kept must not split vertices
    if (!normals) key[2] = kAbsent;
    mesh.indices[c] = table.find_or_add(key);
  }
  const std::vector<uint32_t>& keys = table.keys();
  for (size_t k = 0; k < keys.size(); k += 3) {
    gather<3>(d.positions, keys[k], mesh.positions);
    if (colors) gather<3>(d.colors, keys[k], mesh.colors);
    if (uvs) gather<2>(d.uvs, keys[k + 1], mesh.uvs);
    if (normals) gather<3>(d.normals, keys[k + 2], mesh.normals);
  }
}

}  // namespace

bool load_obj(const char* text, size_t size, Mesh& out, LoadError& error) {
  ObjLists lists;
  ObjReader reader(lists, error);
  if (!reader.read(text, size)) return false;
  reader.warnings(error.warnings);
  build_mesh(lists, out);
  return true;
}

}  // namespace easel
