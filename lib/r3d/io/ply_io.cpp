#include "r3d/io/ply_io.h"

#include "r3d/core/error.h"
#include "r3d/io/mapped_file.h"
#include "r3d/io/number_text.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

namespace r3d {
namespace {

enum class Format { ascii, binary_le, binary_be };

// A PLY scalar type: its size in bytes and whether it is an integer, signed, or a float.
struct Type {
  int size = 0;
  bool is_float = false;
  bool is_signed = false;
};

bool parse_type(const std::string& name, Type& t) {
  static const struct {
    const char* a;
    const char* b;
    Type t;
  } kTypes[] = {{"char", "int8", {1, false, true}},      {"uchar", "uint8", {1, false, false}},
                {"short", "int16", {2, false, true}},    {"ushort", "uint16", {2, false, false}},
                {"int", "int32", {4, false, true}},      {"uint", "uint32", {4, false, false}},
                {"float", "float32", {4, true, true}},   {"double", "float64", {8, true, true}}};
  for (const auto& k : kTypes)
    if (name == k.a || name == k.b) {
      t = k.t;
      return true;
    }
  return false;
}

struct Property {
  std::string name;
  Type type;        // the value's type (a list's items)
  bool list = false;
  Type count_type;  // a list's length
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  int index_of(const std::string& n) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == n) return int(i);
    return -1;
  }
};

// Reads the values of the body one at a time, in the file's format.
class Body {
 public:
  Body(const std::string& path, std::string_view data, std::size_t start, Format format)
      : path_(path), data_(data), at_(start), format_(format) {}

  double value(const Type& t) { return format_ == Format::ascii ? ascii(t) : binary(t); }

  std::size_t remaining() const { return data_.size() - at_; }

  [[noreturn]] void fail(const std::string& what) const {
    if (format_ != Format::ascii)  // a binary body has no lines: the byte says where
      throw IoError(what + " (at byte " + std::to_string(at_) + ")", SourceLoc{path_});
    const std::size_t at = std::min(at_, data_.size());
    const std::size_t line_start = at == 0 ? std::string::npos : data_.rfind('\n', at - 1);
    const std::size_t column = line_start == std::string::npos ? at + 1 : at - line_start;
    throw IoError(what, SourceLoc{path_, int(1 + std::count(data_.begin(), data_.begin() + std::ptrdiff_t(at), '\n')),
                                  int(column)});
  }

 private:
  double ascii(const Type& t) {
    while (true) {
      while (at_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[at_]))) ++at_;
      // A line of the body that starts with "comment" is read past: the Stanford bunny's
      // bun_zipper_res4.ply comments out two faces that way (OpenMesh's reader stopped there).
      if (data_[at_ - 1] != '\n' || data_.compare(at_, 7, "comment") != 0) break;
      const std::size_t eol = data_.find('\n', at_);
      at_ = eol == std::string::npos ? data_.size() : eol;
    }
    const char* begin = data_.data() + at_;
    const char* end = data_.data() + data_.size();
    double v = 0;
    const char* ptr = parse_double(begin, end, v);
    if (ptr == nullptr || (ptr < end && !std::isspace(static_cast<unsigned char>(*ptr))))
      fail(begin == end ? "the file ends before its last element" : "expected a number");
    if (!t.is_float && (v != std::floor(v) || (!t.is_signed && v < 0))) fail("expected an integer");
    at_ = std::size_t(ptr - data_.data());
    // A float property is a float, as in a binary file (and as OpenMesh reads it).
    return t.is_float && t.size == 4 ? double(float(v)) : v;
  }

  double binary(const Type& t) {
    if (remaining() < std::size_t(t.size)) fail("the file ends before its last element");
    unsigned char b[8];
    std::memcpy(b, data_.data() + at_, std::size_t(t.size));
    at_ += std::size_t(t.size);
    const bool swap = (format_ == Format::binary_be) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(b, b + t.size);
    auto get = [&](auto x) {
      std::memcpy(&x, b, sizeof x);
      return double(x);
    };
    if (t.is_float) return t.size == 4 ? get(float()) : get(double());
    switch (t.size) {
      case 1: return t.is_signed ? get(std::int8_t()) : get(std::uint8_t());
      case 2: return t.is_signed ? get(std::int16_t()) : get(std::uint16_t());
      default: return t.is_signed ? get(std::int32_t()) : get(std::uint32_t());
    }
  }

  const std::string& path_;
  std::string_view data_;
  std::size_t at_;
  Format format_;
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body_start = 0;
};

Header read_header(const std::string& path, std::string_view data) {
  Header h;
  std::size_t at = 0;
  int n = 0;
  auto bad = [&](const std::string& what) -> IoError { return IoError(what, SourceLoc{path, n, 1}); };
  bool format = false;
  while (true) {
    const std::size_t eol = data.find('\n', at);
    if (eol == std::string::npos) throw bad("the header has no end_header");
    std::string line(data.substr(at, eol - at));
    at = eol + 1;
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line != "ply") throw bad("not a PLY file (the first line is not 'ply')");
      continue;
    }
    std::istringstream s(line);
    std::string kw, a, b, c, extra;
    s >> kw;
    if (kw == "comment" || kw == "obj_info" || kw.empty()) continue;
    if (kw == "end_header") {
      if (!format) throw bad("no format line before end_header");
      h.body_start = at;
      return h;
    }
    if (kw == "format") {
      if (!(s >> a >> b) || (s >> extra) || (b != "1.0" && b != "1"))
        throw bad("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (a == "ascii") h.format = Format::ascii;
      else if (a == "binary_little_endian") h.format = Format::binary_le;
      else if (a == "binary_big_endian") h.format = Format::binary_be;
      else throw bad("unknown format '" + a + "'");
      format = true;
    } else if (kw == "element") {
      Element e;
      if (!(s >> e.name >> a) || (s >> extra)) throw bad("expected 'element NAME COUNT'");
      const auto [ptr, ec] = std::from_chars(a.data(), a.data() + a.size(), e.count);
      if (ec != std::errc() || ptr != a.data() + a.size()) throw bad("element count '" + a + "' is not a count");
      // Every element takes at least a byte: a larger count is wrong (and never reaches an allocation).
      if (e.count > data.size()) throw bad("element count " + a + " is more than the file holds");
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elements.empty()) throw bad("a property before any element");
      Property p;
      if (!(s >> a)) throw bad("expected 'property TYPE NAME'");
      if (a == "list") {
        p.list = true;
        if (!(s >> b >> c >> p.name) || (s >> extra) || !parse_type(b, p.count_type) || !parse_type(c, p.type) ||
            p.count_type.is_float)
          throw bad("expected 'property list COUNT_TYPE TYPE NAME' with an integer count type");
      } else if (!parse_type(a, p.type) || !(s >> p.name) || (s >> extra)) {
        throw bad("expected 'property TYPE NAME' with a PLY type");
      }
      h.elements.back().properties.push_back(std::move(p));
    } else {
      throw bad("unexpected '" + line.substr(0, 40) + "' in the header");
    }
  }
}

}  // namespace

Mesh read_ply(const std::string& path) {
  const MappedFile file(path, "PLY");
  const std::string_view data = file.text();
  const Header h = read_header(path, data);
  Body body(path, data, h.body_start, h.format);
  Mesh m;
  bool normals = true, uvs = false;
  std::size_t vertex_count = 0;
  // Every face's corners one after the other, and the number of corners of each.
  std::vector<std::uint32_t> corners;
  std::vector<std::uint32_t> sizes;
  std::vector<double> values;
  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int xyz[3] = {e.index_of("x"), e.index_of("y"), e.index_of("z")};
    int nxyz[3] = {e.index_of("nx"), e.index_of("ny"), e.index_of("nz")};
    // Texture coordinates go by several names: u,v (Blender), s,t (Meshlab), texture_u,texture_v.
    int uv[2] = {-1, -1};
    for (const auto& [a, b] : {std::pair{"u", "v"}, std::pair{"s", "t"}, std::pair{"texture_u", "texture_v"},
                                std::pair{"texture_s", "texture_t"}})
      if (uv[0] < 0 && e.index_of(a) >= 0 && e.index_of(b) >= 0) uv[0] = e.index_of(a), uv[1] = e.index_of(b);
    int ring = e.index_of("vertex_indices");
    if (ring < 0) ring = e.index_of("vertex_index");
    if (is_vertex) {
      for (int k : xyz)
        if (k < 0 || e.properties[std::size_t(k)].list) body.fail("the vertex element needs properties x, y and z");
      normals = std::all_of(nxyz, nxyz + 3, [&](int k) { return k >= 0 && !e.properties[std::size_t(k)].list; });
      uvs = std::all_of(uv, uv + 2, [&](int k) { return k >= 0 && !e.properties[std::size_t(k)].list; });
      vertex_count = std::size_t(e.count);
      m.positions.reserve(vertex_count);
      if (normals) m.normals.reserve(vertex_count);
    }
    if (is_face && (ring < 0 || !e.properties[std::size_t(ring)].list))
      body.fail("the face element needs a list property vertex_indices");
    for (std::uint64_t i = 0; i < e.count; ++i) {
      values.assign(e.properties.size(), 0.0);
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        const Property& prop = e.properties[p];
        if (!prop.list) {
          values[p] = body.value(prop.type);
          continue;
        }
        const double len = body.value(prop.count_type);
        // Each item takes at least a byte: a longer list is wrong.
        if (len < 0 || len > double(body.remaining())) body.fail("a list longer than the rest of the file");
        const bool keep = is_face && int(p) == ring;
        for (std::size_t j = 0; j < std::size_t(len); ++j) {
          const double v = body.value(prop.type);
          if (keep) {
            if (!(v >= 0 && v < 4294967295.0)) body.fail("a face names a vertex that is not there");
            corners.push_back(std::uint32_t(v));
          }
        }
        if (keep) sizes.push_back(std::uint32_t(len));
      }
      if (is_vertex) {
        m.positions.emplace_back(values[std::size_t(xyz[0])], values[std::size_t(xyz[1])], values[std::size_t(xyz[2])]);
        if (normals)
          m.normals.emplace_back(values[std::size_t(nxyz[0])], values[std::size_t(nxyz[1])], values[std::size_t(nxyz[2])]);
        if (uvs) m.uvs.emplace_back(values[std::size_t(uv[0])], values[std::size_t(uv[1])]);
      }
    }
  }
  std::size_t start = 0;
  for (const std::uint32_t n : sizes) {
    const std::uint32_t* f = corners.data() + start;
    for (std::size_t j = 0; j < n; ++j)
      if (f[j] >= vertex_count)
        throw IoError("a face names vertex " + std::to_string(f[j]) + " of " + std::to_string(vertex_count), SourceLoc{path});
    for (std::size_t j = 1; j + 1 < n; ++j) m.triangles.emplace_back(f[0], f[j], f[j + 1]);
    start += n;
  }
  for (const vec2& t : m.uvs)
    if (!std::isfinite(t.x) || !std::isfinite(t.y)) {
      m.uvs.clear();
      break;
    }
  // Normals are kept only when every one is a usable direction.
  for (auto& n : m.normals) {
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(len > 0) || !std::isfinite(len)) {
      m.normals.clear();
      break;
    }
    n /= len;
  }
  return m;
}

}  // namespace r3d
