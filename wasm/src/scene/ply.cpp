// Stanford PLY: a text header that declares elements and their typed properties,
// then a body in ASCII or binary, either byte order.
//
// The header becomes a Layout: each element's count and properties, and the role
// each property plays in the mesh (x, nx, red, u, the face's index list, or none,
// for properties such as confidence that are read past). One routine, BodyReader,
// then reads the body over either AsciiValues (blank-separated tokens, one element
// per line) or BinaryValues (packed fields): what a property means, and every
// check on its value, is written once for both.
#include <algorithm>
#include <initializer_list>
#include <string>
#include <vector>

#include "scene/formats.h"
#include "scene/parse.h"

namespace easel {
namespace {

using text::Number;

// ---- Types and layout ---------------------------------------------------------

enum class Type : uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeInfo {
  const char* name;        // as PLY 1.0 named it
  const char* sized_name;  // the later spelling; both are in use
  unsigned size;
  bool integer;
  double min, max;
};

constexpr TypeInfo kTypes[] = {
    {"char", "int8", 1, true, -128, 127},
    {"uchar", "uint8", 1, true, 0, 255},
    {"short", "int16", 2, true, -32768, 32767},
    {"ushort", "uint16", 2, true, 0, 65535},
    {"int", "int32", 4, true, -2147483648.0, 2147483647.0},
    {"uint", "uint32", 4, true, 0, 4294967295.0},
    {"float", "float32", 4, false, 0, 0},
    {"double", "float64", 8, false, 0, 0},
};

const TypeInfo& info(Type t) { return kTypes[unsigned(t)]; }

bool find_type(std::string_view name, Type& type) {
  for (unsigned t = 0; t < 8; ++t) {
    if (name == kTypes[t].name || name == kTypes[t].sized_name) {
      type = Type(t);
      return true;
    }
  }
  return false;
}

enum class Role : uint8_t { none, x, y, z, nx, ny, nz, red, green, blue, u, v, face, count };

struct Property {
  std::string name;
  size_t line = 0;  // in the header
  Type type = Type::float32;
  bool list = false;
  Type count_type = Type::uint8;
  Role role = Role::none;
  double divisor = 1;  // uchar colours are 0..255, the mesh's are 0..1
};

struct Element {
  std::string name;
  uint64_t count = 0;
  size_t line = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little_endian, big_endian };

struct Layout {
  Format format = Format::ascii;
  std::vector<Element> elements;
  size_t body = 0;          // offset of the first byte after the end_header line
  size_t header_lines = 0;  // lines up to and including end_header
  uint64_t vertices = 0;
  bool normals = false, colors = false, uvs = false;
};

bool is_colour(Role r) { return r == Role::red || r == Role::green || r == Role::blue; }

// ---- Header -----------------------------------------------------------------

class HeaderReader {
 public:
  HeaderReader(Layout& layout, LoadError& error) : l_(layout), error_(error) {}

  bool read(const uint8_t* data, size_t size) {
    const char* text = reinterpret_cast<const char*>(data);
    text::Lines lines(text, text + size);
    std::string_view line;
    lines.next(line);  // "ply", as load_model saw
    bool have_format = false;
    while (lines.next(line)) {
      line_ = lines.number();
      text::Tokens tokens(line);
      const std::string_view key = tokens.next();
      if (key.empty() || key == "comment" || key == "obj_info") continue;
      if (key == "end_header") {
        if (!have_format) return fail_header("no 'format' line before 'end_header'");
        l_.body = size_t(lines.rest() - text);
        l_.header_lines = line_;
        return assign_roles();
      }
      bool ok = key == "format"     ? format(tokens, have_format)
                : key == "element"  ? element(tokens)
                : key == "property" ? property(tokens)
                                    : fail("unknown keyword " + text::quoted(key));
      if (!ok) return false;
    }
    return fail_header("the file ends before 'end_header' (truncated?)");
  }

 private:
  bool fail(const std::string& why) { return fail_at(line_, why); }
  bool fail_at(size_t line, const std::string& why) {
    error_.message = "PLY header line " + std::to_string(line) + ": " + why;
    return false;
  }
  bool fail_header(const std::string& why) {
    error_.message = "PLY header: " + why;
    return false;
  }

  // Names go into every later message about their element or property, so they
  // must be printable ASCII, as PLY's header is; any other byte is refused here,
  // quoted, rather than carried raw into messages (a NUL would cut one short).
  bool printable(const char* what, const std::string& name) {
    for (const unsigned char c : name)
      if (c < 0x21 || c > 0x7e)
        return fail(std::string(what) + " name " + text::quoted(name) + " is not printable ASCII");
    return true;
  }

  bool format(text::Tokens& tokens, bool& have_format) {
    if (have_format) return fail("a second 'format' line");
    const std::string_view name = tokens.next(), version = tokens.next();
    if (name == "ascii") l_.format = Format::ascii;
    else if (name == "binary_little_endian") l_.format = Format::little_endian;
    else if (name == "binary_big_endian") l_.format = Format::big_endian;
    else return fail("unknown format " + text::quoted(name) + " (ascii, binary_little_endian or binary_big_endian)");
    if (version != "1.0") return fail("unsupported version " + text::quoted(version) + " (only 1.0)");
    have_format = true;
    return true;
  }

  bool element(text::Tokens& tokens) {
    Element e;
    e.name = std::string(tokens.next());
    e.line = line_;
    const std::string_view count = tokens.next();
    int64_t n = 0;
    if (e.name.empty() || count.empty()) return fail("'element' needs a name and a count");
    if (!printable("element", e.name)) return false;
    if (text::parse_integer(count, n) != Number::ok || n < 0)
      return fail("element " + e.name + " has count " + text::quoted(count) + ", not a count");
    for (const Element& other : l_.elements)
      if (other.name == e.name) return fail("a second element " + e.name);
    e.count = uint64_t(n);
    l_.elements.push_back(std::move(e));
    return true;
  }

  bool property(text::Tokens& tokens) {
    if (l_.elements.empty()) return fail("a property before any element");
    Property p;
    p.line = line_;
    std::string_view type = tokens.next();
    if (type == "list") {
      p.list = true;
      const std::string_view count_type = tokens.next();
      if (!find_type(count_type, p.count_type)) return fail("unknown list count type " + text::quoted(count_type));
      if (!info(p.count_type).integer)
        return fail("list count type " + text::quoted(count_type) + " is not an integer type");
      type = tokens.next();
    }
    if (type.empty()) return fail("'property' needs a type and a name");
    if (!find_type(type, p.type)) return fail("unknown property type " + text::quoted(type));
    p.name = std::string(tokens.next());
    if (p.name.empty()) return fail("'property' needs a type and a name");
    if (!printable("property", p.name)) return false;
    if (!tokens.done()) return fail("unexpected " + text::quoted(tokens.rest()) + " after the property name");
    Element& e = l_.elements.back();
    for (const Property& other : e.properties)
      if (other.name == p.name) return fail("a second property " + p.name + " in element " + e.name);
    e.properties.push_back(std::move(p));
    return true;
  }

  // Names to roles. A stream is read only if all of its properties are there
  // (nx and ny without nz give no normals); the others are read past.
  bool assign_roles() {
    Element* vertex = find_element("vertex");
    Element* face = find_element("face");
    if (!vertex) return fail_header("no element vertex");
    if (!face) return fail_header("no element face, so the file has no triangles");
    l_.vertices = vertex->count;
    if (!group(*vertex, {"x", "y", "z"}, Role::x))
      return fail_at(vertex->line, "element vertex needs scalar properties x, y and z");
    l_.normals = group(*vertex, {"nx", "ny", "nz"}, Role::nx);
    l_.colors = group(*vertex, {"red", "green", "blue"}, Role::red);
    if (l_.colors && !colour_types(*vertex)) return false;
    l_.uvs = group(*vertex, {"u", "v"}, Role::u) || group(*vertex, {"s", "t"}, Role::u) ||
             group(*vertex, {"texture_u", "texture_v"}, Role::u) || group(*vertex, {"texture_s", "texture_t"}, Role::u);
    return face_list(*face);
  }

  Element* find_element(const char* name) {
    for (Element& e : l_.elements)
      if (e.name == name) return &e;
    return nullptr;
  }

  // Gives consecutive roles from `first` to the named scalar properties, if all exist.
  static bool group(Element& e, std::initializer_list<const char*> names, Role first) {
    std::vector<Property*> found;
    for (const char* name : names) {
      auto it = std::find_if(e.properties.begin(), e.properties.end(),
                             [&](const Property& p) { return p.name == name && !p.list; });
      if (it == e.properties.end()) return false;
      found.push_back(&*it);
    }
    for (size_t i = 0; i < found.size(); ++i) found[i]->role = Role(unsigned(first) + i);
    return true;
  }

  bool colour_types(Element& vertex) {
    for (Property& p : vertex.properties) {
      if (!is_colour(p.role)) continue;
      if (p.type == Type::uint8) p.divisor = 255;
      else if (p.type != Type::float32 && p.type != Type::float64)
        return fail_at(p.line, "colour property " + p.name + " is " + info(p.type).name +
                                   "; colours must be uchar (0..255) or float (0..1)");
    }
    return true;
  }

  bool face_list(Element& face) {
    for (Property& p : face.properties) {
      if (p.name != "vertex_indices" && p.name != "vertex_index") continue;
      if (!p.list) return fail_at(p.line, "property " + p.name + " must be a list");
      if (!info(p.type).integer)
        return fail_at(p.line, "property " + p.name + " has type " + info(p.type).name + "; indices must be integers");
      p.role = Role::face;
      return true;
    }
    return fail_at(face.line, "element face has no list property vertex_indices");
  }

  Layout& l_;
  LoadError& error_;
  size_t line_ = 1;
};

// ---- Values -------------------------------------------------------------------

// The body as text: each element on its own line, values separated by blanks.
class AsciiValues {
 public:
  static constexpr const char* kContainer = "line";
  static constexpr const char* kEndHint = "";
  static constexpr uint64_t kSlack = 1;  // bytes a plausible body may lack: the last line's '\n'

  AsciiValues(const uint8_t* begin, const uint8_t* end, size_t first_line)
      : lines_(reinterpret_cast<const char*>(begin), reinterpret_cast<const char*>(end), first_line),
        end_(reinterpret_cast<const char*>(end)) {}

  static uint64_t min_size(Type) { return 2; }  // a digit, and a blank or the line's end
  uint64_t remaining() const { return uint64_t(end_ - lines_.rest()); }

  bool next_element() {  // blank lines are passed over
    for (std::string_view line; lines_.next(line);) {
      tokens_ = text::Tokens(line);
      if (!tokens_.done()) return true;
    }
    return false;
  }

  Number value(Type type, double& v) {
    token_ = tokens_.next();
    const TypeInfo& t = info(type);
    if (!t.integer) return text::parse_real(token_, v);
    int64_t i = 0;
    const Number n = text::parse_integer(token_, i);
    if (n != Number::ok) return n;
    if (double(i) < t.min || double(i) > t.max) return Number::out_of_range;
    v = double(i);
    return Number::ok;
  }

  bool element_done() { return tokens_.done(); }
  bool finished() { return !next_element(); }
  std::string_view token() const { return token_; }
  std::string_view rest() { return tokens_.rest(); }
  std::string where() const { return "line " + std::to_string(lines_.number()); }

 private:
  text::Lines lines_;
  const char* end_;
  text::Tokens tokens_;
  std::string_view token_;
};

// The body as packed fields in the file's byte order.
class BinaryValues {
 public:
  static constexpr const char* kContainer = "file";
  static constexpr const char* kEndHint = " (truncated?)";
  static constexpr uint64_t kSlack = 0;

  BinaryValues(const uint8_t* data, size_t body, size_t size, bool big_endian)
      : data_(data), p_(data + body), end_(data + size), swap_(big_endian != host_is_big_endian()) {}

  static uint64_t min_size(Type t) { return info(t).size; }
  uint64_t remaining() const { return uint64_t(end_ - p_); }
  bool next_element() { return p_ != end_; }

  Number value(Type type, double& v) {
    const unsigned n = info(type).size;
    if (size_t(end_ - p_) < n) return Number::missing;
    uint8_t b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if (swap_) std::reverse(b, b + n);
    v = decode(type, b);
    return Number::ok;  // NaN and infinity are caught where a value is used
  }

  bool element_done() { return true; }  // no separators to check
  bool finished() { return p_ == end_; }
  std::string_view token() const { return {}; }
  std::string_view rest() { return {}; }
  std::string where() const { return "byte " + std::to_string(p_ - data_); }

 private:
  static bool host_is_big_endian() {
    const uint16_t probe = 1;
    uint8_t first;
    std::memcpy(&first, &probe, 1);
    return first == 0;
  }

  template <class T>
  static double as(const uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return double(v);
  }

  static double decode(Type type, const uint8_t* b) {
    switch (type) {
      case Type::int8: return as<int8_t>(b);
      case Type::uint8: return as<uint8_t>(b);
      case Type::int16: return as<int16_t>(b);
      case Type::uint16: return as<uint16_t>(b);
      case Type::int32: return as<int32_t>(b);
      case Type::uint32: return as<uint32_t>(b);
      case Type::float32: return as<float>(b);
      case Type::float64: return as<double>(b);
    }
    return 0;
  }

  const uint8_t* data_;
  const uint8_t* p_;
  const uint8_t* end_;
  bool swap_;
};

// ---- Body ---------------------------------------------------------------------

template <class Values>
class BodyReader {
 public:
  BodyReader(const Layout& layout, Values& values, Mesh& mesh, LoadError& error)
      : l_(layout), values_(values), mesh_(mesh), error_(error) {}

  bool read() {
    if (!plausible()) return false;
    allocate();
    for (const Element& e : l_.elements)
      if (!element(e)) return false;
    if (!values_.finished())
      return fail("PLY " + values_.where() + ": data follows the last element (are the header's counts right?)");
    if (mesh_.indices.empty()) return fail("PLY: element face is empty, so the file has no triangles");
    return true;
  }

 private:
  bool fail(const std::string& message) {
    error_.message = message;
    return false;
  }
  bool fail(const Element& e, uint64_t i, const Property* p, const std::string& why) {
    return fail("PLY element " + e.name + " " + std::to_string(i) + " (" + values_.where() + ")" +
                (p ? ", property " + p->name : std::string()) + ": " + why);
  }

  static std::string bytes(uint64_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

  // Refuses counts the rest of the file cannot hold, and counts past the
  // limits, before anything is allocated for them. Each element needs at least
  // its fixed-size fields and its lists' counts; list items are not counted, so
  // that a bad list is reported as such, where it is.
  bool plausible() {
    const uint64_t total = values_.remaining();
    uint64_t budget = total + Values::kSlack;
    for (const Element& e : l_.elements) {
      uint64_t least = 0;
      for (const Property& p : e.properties) least += Values::min_size(p.list ? p.count_type : p.type);
      const std::string where =
          "PLY header line " + std::to_string(e.line) + ": element " + e.name + " " + std::to_string(e.count);
      if (least && e.count > budget / least) {
        const uint64_t left = std::min(budget, total);
        return fail(where + " needs at least " + bytes(least) + " each, but " +
                    (left == total ? "only " + bytes(total) + " follow the header"
                                   : "only " + std::to_string(left) + " of the " + bytes(total) +
                                         " after the header are left for it") +
                    " (a wrong count, or a truncated file)");
      }
      budget -= e.count * least;
      if (e.name == "vertex" && e.count > kMaxVertices)
        return fail(where + " is more than the " + std::to_string(kMaxVertices) + " vertices a model may have");
      if (e.name == "face" && e.count > kMaxTriangles)
        return fail(where + " is more than the " + std::to_string(kMaxTriangles) + " triangles a model may have");
    }
    return true;
  }

  void allocate() {
    const size_t n = size_t(l_.vertices);
    mesh_.positions.resize(3 * n);
    if (l_.normals) mesh_.normals.resize(3 * n);
    if (l_.colors) mesh_.colors.resize(3 * n);
    if (l_.uvs) mesh_.uvs.resize(2 * n);
    for (const Element& e : l_.elements)
      if (e.name == "face") mesh_.indices.reserve(3 * size_t(e.count));  // most faces are triangles
    // Where each role's value goes: stream, and component within the vertex. A
    // stream the file does not give is empty, and no property plays its roles.
    auto at = [&](Role r, std::vector<float>& stream, unsigned stride, unsigned component) {
      if (!stream.empty()) slot_[unsigned(r)] = {stream.data() + component, stride};
    };
    for (unsigned c = 0; c < 3; ++c) {
      at(Role(unsigned(Role::x) + c), mesh_.positions, 3, c);
      at(Role(unsigned(Role::nx) + c), mesh_.normals, 3, c);
      at(Role(unsigned(Role::red) + c), mesh_.colors, 3, c);
    }
    at(Role::u, mesh_.uvs, 2, 0);
    at(Role::v, mesh_.uvs, 2, 1);
  }

  bool element(const Element& e) {
    if (e.properties.empty()) return true;  // nothing in the body for it
    for (uint64_t i = 0; i < e.count; ++i) {
      if (!values_.next_element())
        return fail("PLY element " + e.name + " " + std::to_string(i) +
                    ": the file ends before it, but the header promises " + std::to_string(e.count) + " " + e.name +
                    " elements (truncated?)");
      for (const Property& p : e.properties)
        if (!(p.list ? list(e, i, p) : scalar(e, i, p))) return false;
      if (!values_.element_done())
        return fail(e, i, nullptr, "more values than the header declares (" + text::quoted(values_.rest()) + ")");
    }
    return true;
  }

  std::string reason(Number n, Type type) {
    if (n == Number::missing)
      return std::string("the ") + Values::kContainer + " ends before this value" + Values::kEndHint;
    std::string why = text::describe(n, values_.token());
    return n == Number::out_of_range ? why + " for " + info(type).name : why;
  }

  // Reads one value of property p. A property read past need only be a number
  // of its type: NaN or overflow there harms nothing.
  Number next(const Property& p, Type type, double& v) {
    const Number n = values_.value(type, v);
    const bool harmless =
        p.role == Role::none && !info(type).integer && (n == Number::not_finite || n == Number::out_of_range);
    return harmless ? Number::ok : n;
  }

  bool scalar(const Element& e, uint64_t i, const Property& p) {
    double v;
    const Number n = next(p, p.type, v);
    if (n != Number::ok) return fail(e, i, &p, reason(n, p.type));
    return p.role == Role::none || store(e, i, p, v);
  }

  bool store(const Element& e, uint64_t i, const Property& p, double v) {
    if (!std::isfinite(v)) return fail(e, i, &p, "not a finite number (" + text::shown(v) + ")");
    float f;
    if (!to_float(v / p.divisor, f)) return fail(e, i, &p, "too large for a 32-bit float (" + text::shown(v) + ")");
    if (is_colour(p.role) && !(f >= 0 && f <= 1))
      return fail(e, i, &p, "colour " + text::shown(v) + " is outside 0..1");
    const Slot& s = slot_[unsigned(p.role)];
    s.base[size_t(i) * s.stride] = f;
    return true;
  }

  // A list is its count, then that many values.
  bool list(const Element& e, uint64_t i, const Property& p) {
    double count;
    const Number n = next(p, p.count_type, count);
    if (n != Number::ok) return fail(e, i, &p, reason(n, p.count_type));
    if (count < 0) return fail(e, i, &p, "a list cannot have " + text::shown(count) + " values");
    if (p.role == Role::face && count < 3)
      return fail(e, i, &p, "a face needs at least 3 vertices (the list has " + text::shown(count) + ")");
    corners_.clear();
    for (uint64_t k = 0; k < uint64_t(count); ++k) {
      double v;
      const Number item = next(p, p.type, v);
      if (item == Number::missing)
        return fail(e, i, &p,
                    "the list says " + text::shown(count) + " values, but the " + Values::kContainer + " ends after " +
                        std::to_string(k) + Values::kEndHint);
      if (item != Number::ok) return fail(e, i, &p, reason(item, p.type));
      if (p.role == Role::face && !corner(e, i, p, v)) return false;
    }
    return p.role != Role::face || fan(e, i, p);
  }

  bool corner(const Element& e, uint64_t i, const Property& p, double v) {
    if (v < 0 || v >= double(l_.vertices))
      return fail(e, i, &p,
                  "vertex index " + text::shown(v) + " is out of range " +
                      (l_.vertices ? "(the file has " + std::to_string(l_.vertices) + " vertices: 0.." +
                                         std::to_string(l_.vertices - 1) + ")"
                                   : std::string("(the file has no vertices)")));
    corners_.push_back(uint32_t(v));
    return true;
  }

  // A polygon c0 c1 ... becomes the fan (c0, c1, c2), (c0, c2, c3), ...
  bool fan(const Element& e, uint64_t i, const Property& p) {
    const size_t triangles = corners_.size() - 2;
    if (mesh_.indices.size() / 3 + triangles > kMaxTriangles)
      return fail(e, i, &p, "more than the " + std::to_string(kMaxTriangles) + " triangles a model may have");
    for (size_t k = 1; k + 1 < corners_.size(); ++k) {
      mesh_.indices.push_back(corners_[0]);
      mesh_.indices.push_back(corners_[k]);
      mesh_.indices.push_back(corners_[k + 1]);
    }
    return true;
  }

  struct Slot {
    float* base = nullptr;
    unsigned stride = 0;
  };

  const Layout& l_;
  Values& values_;
  Mesh& mesh_;
  LoadError& error_;
  Slot slot_[unsigned(Role::count)];
  std::vector<uint32_t> corners_;  // of the face being read; keeps its capacity
};

template <class Values>
bool read_body(const Layout& layout, Values values, Mesh& mesh, LoadError& error) {
  return BodyReader<Values>(layout, values, mesh, error).read();
}

}  // namespace

bool load_ply(const uint8_t* data, size_t size, Mesh& out, LoadError& error) {
  Layout layout;
  if (!HeaderReader(layout, error).read(data, size)) return false;
  if (layout.format == Format::ascii)
    return read_body(layout, AsciiValues(data + layout.body, data + size, layout.header_lines + 1), out, error);
  return read_body(layout, BinaryValues(data, layout.body, size, layout.format == Format::big_endian), out, error);
}

}  // namespace easel
