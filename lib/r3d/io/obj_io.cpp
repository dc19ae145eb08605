#include "r3d/io/obj_io.h"

#include "r3d/core/error.h"
#include "r3d/core/huge_pages.h"
#include "r3d/core/thread_pool.h"
#include "r3d/core/uninit_vector.h"
#include "r3d/io/mapped_file.h"
#include "r3d/io/number_text.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <utility>

namespace r3d {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The next whitespace-separated word of `line` from `at`; empty at the end.
std::string_view word(std::string_view line, std::size_t& at) {
  while (at < line.size() && is_space(line[at])) ++at;
  const std::size_t start = at;
  while (at < line.size() && !is_space(line[at])) ++at;
  return line.substr(start, at - start);
}

bool parse_number(std::string_view w, double& x) {
  if (!w.empty() && w[0] == '+') w.remove_prefix(1);
  const char* end = w.data() + w.size();
  return parse_double(w.data(), end, x) == end;
}

// A corner's number for a list of `count` items so far: 1-based, or negative counting back.
// -1 when it names nothing that exists.
long resolve(std::string_view w, long count) {
  long i = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), i);
  if (ec != std::errc() || end != w.data() + w.size() || i == 0 || i > count || i < -count) return -1;
  return i > 0 ? i - 1 : count + i;
}

// A face corner's vertex, texture coordinate and normal, 0-based; kNone where it names none.
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
struct Corner {
  std::uint32_t v, vt, vn;
};

struct CornerKey {
  std::uint32_t v, vt, vn;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    return std::hash<std::uint64_t>()(std::uint64_t(k.v) | std::uint64_t(k.vt) << 32) ^
           (std::hash<std::uint32_t>()(k.vn) * 0x9e3779b97f4a7c15ull);
  }
};

// What the keyword of a line is, after a '#' comment is cut off: a statement is read only by
// what its first word says, so that the counting pass and the reading pass agree.
std::string_view statement(std::string_view& line, std::size_t& at) {
  if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  at = 0;
  return word(line, at);
}

// What a chunk holds (from the counting pass), or comes before it (after the prefix sums).
struct Counts {
  long lines = 0, positions = 0, normals = 0, texcoords = 0, faces = 0, corners = 0;
};

// A piece of the file, whole lines.
struct Chunk {
  std::string_view text;
  Counts count, before;
  // The material statements the texture is found by: the chunk's mtllib values before its
  // first usemtl, and that usemtl's value.
  std::vector<std::string_view> libraries;
  std::string_view used;
  bool uses_material = false;
  // What the reading pass reads besides the vertices (which go straight into the mesh): every
  // face's corners one after the other, and the number of corners of each face.
  std::vector<Corner> corners;
  std::vector<std::uint32_t> sizes;
  bool all_vt = true, all_vn = true;  // every corner names a texture coordinate, a normal
  std::vector<std::size_t> extras;    // corners that need a vertex of their own (see read_obj)
  std::exception_ptr error;
};

// Each line as a string_view without its '\n', in order.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    f(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

// The value of a statement: the rest of the line after its keyword, trimmed.
std::string_view rest_of(std::string_view line, std::size_t at) {
  while (at < line.size() && is_space(line[at])) ++at;
  std::size_t end = line.size();
  while (end > at && is_space(line[end - 1])) --end;
  return line.substr(at, end - at);
}

// The counting pass: lines, v/vn/vt statements and the material statements.
void count(Chunk& c) {
  Counts& n = c.count;
  for_each_line(c.text, [&](std::string_view line) {
    ++n.lines;
    std::size_t at = 0;
    while (at < line.size() && is_space(line[at])) ++at;
    const std::size_t start = at;
    while (at < line.size() && !is_space(line[at]) && line[at] != '#') ++at;
    const std::string_view kw = line.substr(start, at - start);
    if (kw.empty() || kw.size() > 6) return;
    if (kw == "v") ++n.positions;
    else if (kw == "vn") ++n.normals;
    else if (kw == "vt") ++n.texcoords;
    else if ((kw == "mtllib" || kw == "usemtl") && !c.uses_material) {
      std::size_t after;
      statement(line, after);
      if (kw == "usemtl") c.used = rest_of(line, after), c.uses_material = !c.used.empty();
      else c.libraries.push_back(rest_of(line, after));
    }
  });
}

// Where the reading pass writes the vertices: the whole file's arrays, each chunk at its place.
struct Arrays {
  vec3* positions;
  vec3* normals;
  vec2* texcoords;
};

// How far the reading pass has come: the numbers of items written, which are also the numbers
// defined so far (what corners may name), and the end of the chunk's places.
struct Cursor {
  Counts at, end;
  // A chunk never writes past the room it counted; the passes would have to disagree.
  static void room(long at, long end) {
    if (at >= end) throw std::logic_error("the OBJ reader's counting and reading passes disagree");
  }
};

// The common lines, well formed ("v x y z", "vn x y z", "vt u ...", "f a b c ...", each
// corner a, a/t, a//n or a/t/n), read without splitting them into words first: the reader's
// inner loop. False, with nothing read, for anything else (a comment, another statement, an
// error), which the general path then reads or reports exactly.
struct Fast {
  const char* p;
  const char* end;

  void skip_space() {
    while (p < end && is_space(*p)) ++p;
  }
  bool at_break() const { return p == end || is_space(*p); }
  bool number(double& x) {
    skip_space();
    if (p < end && *p == '+') ++p;
    const char* q = parse_double(p, end, x);
    if (q == nullptr || q == p) return false;
    p = q;
    return at_break();
  }
  // A corner's number, resolved as resolve() does; false where resolve would say -1.
  bool index(long count, std::uint32_t& i) {
    const bool negative = p < end && *p == '-';
    const char* q = p + negative;
    long v = 0;
    const char* digits = q;
    while (q < end && *q >= '0' && *q <= '9' && q - digits < 12) v = v * 10 + (*q++ - '0');
    if (q == digits || (q < end && *q >= '0' && *q <= '9') || v == 0 || v > count) return false;
    p = q;
    i = std::uint32_t(negative ? count - v : v - 1);
    return true;
  }
};

bool read_fast(std::string_view line, Chunk& c, const Arrays& out, Cursor& cur) {
  if (line.size() < 2 || !is_space(line[1] == 'n' || line[1] == 't' ? (line.size() > 2 ? line[2] : '#') : line[1]))
    return false;
  Counts& at = cur.at;
  Fast f{line.data() + 1, line.data() + line.size()};
  if (line[0] == 'v') {
    double x[3];
    if (line[1] == 't') {  // "vt u [v [w]]": w is read past
      ++f.p;
      if (!f.number(x[0])) return false;
      f.skip_space();
      x[1] = 0;
      if (f.p < f.end && !f.number(x[1])) return false;
      f.skip_space();
      if (f.p < f.end && !f.number(x[2])) return false;
      f.skip_space();
      if (f.p < f.end) return false;
      Cursor::room(at.texcoords, cur.end.texcoords);
      out.texcoords[at.texcoords++] = vec2(x[0], x[1]);
      return true;
    }
    const bool normal = line[1] == 'n';
    f.p += normal;
    if (!f.number(x[0]) || !f.number(x[1]) || !f.number(x[2])) return false;
    long& n = normal ? at.normals : at.positions;
    Cursor::room(n, normal ? cur.end.normals : cur.end.positions);
    (normal ? out.normals : out.positions)[n++] = vec3(x[0], x[1], x[2]);
    return true;
  }
  if (line[0] != 'f' || line[1] == 'n' || line[1] == 't') return false;
  const std::size_t first = c.corners.size();
  long k = 0;
  bool all_vt = true, all_vn = true;
  for (f.skip_space(); f.p < f.end; f.skip_space(), ++k) {
    Corner corner{kNone, kNone, kNone};
    bool ok = f.index(at.positions, corner.v);
    if (ok && f.p < f.end && *f.p == '/') {
      ++f.p;
      if (f.p < f.end && *f.p != '/') ok = f.index(at.texcoords, corner.vt);
      else if (f.p == f.end || is_space(*f.p)) ok = false;  // "1/" is the general path's error
      if (ok && f.p < f.end && *f.p == '/') {
        ++f.p;
        ok = f.index(at.normals, corner.vn);
      }
    }
    if (!ok || !f.at_break()) {
      c.corners.resize(first);
      return false;
    }
    c.corners.push_back(corner);
    all_vt &= corner.vt != kNone;
    all_vn &= corner.vn != kNone;
  }
  if (k < 3) {
    c.corners.resize(first);
    return false;
  }
  c.sizes.push_back(std::uint32_t(k));
  c.all_vt &= all_vt;
  c.all_vn &= all_vn;
  return true;
}

// The reading pass, with the counts before the chunk known, so that negative corner numbers
// and the check that a corner names something already defined work as in one sequential read.
void read_chunk(Chunk& c, const std::string& path, const Arrays& out) {
  Cursor cur{c.before, c.before};
  Counts& at = cur.at;
  cur.end.positions += c.count.positions, cur.end.normals += c.count.normals;
  cur.end.texcoords += c.count.texcoords;
  // A corner takes at least two bytes ("1 "), a face eight ("f 1 2 3\n"): room enough.
  c.corners.reserve(c.text.size() / 2 + 1);
  c.sizes.reserve(c.text.size() / 8 + 1);
  long n = c.before.lines;
  for_each_line(c.text, [&](std::string_view line) {
    ++n;
    if (read_fast(line, c, out, cur)) return;
    const std::string_view whole = line;
    // At the word w of the line (an empty w at the line's end).
    auto bad = [&](std::string_view w, const std::string& what) {
      const int column = w.empty() ? int(line.size()) + 1 : int(w.data() - whole.data()) + 1;
      return IoError(what, SourceLoc{path, int(n), column});
    };
    std::size_t word_at;
    const std::string_view kw = statement(line, word_at);
    if (kw == "v" || kw == "vn" || kw == "vt") {
      const int needed = kw == "vt" ? 1 : 3;
      double x[3] = {0, 0, 0};
      for (int k = 0; k < needed; ++k) {
        const std::string_view w = word(line, word_at);
        if (!parse_number(w, x[k]))
          throw bad(w, "'" + std::string(kw) + "' needs " + std::to_string(needed) + " numbers" +
                    (w.empty() ? "" : ", not '" + std::string(w) + "'"));
      }
      // vt's v (and w, unused) are optional, but numbers when given.
      for (int k = 1; kw == "vt" && k < 3; ++k) {
        const std::string_view w = word(line, word_at);
        if (w.empty()) break;
        if (!parse_number(w, x[k])) throw bad(w, "'vt' takes numbers, not '" + std::string(w) + "'");
      }
      if (kw == "v") {
        Cursor::room(at.positions, cur.end.positions);
        out.positions[at.positions++] = vec3(x[0], x[1], x[2]);
      } else if (kw == "vn") {
        Cursor::room(at.normals, cur.end.normals);
        out.normals[at.normals++] = vec3(x[0], x[1], x[2]);
      } else {
        Cursor::room(at.texcoords, cur.end.texcoords);
        out.texcoords[at.texcoords++] = vec2(x[0], x[1]);
      }
    } else if (kw == "f") {
      long k = 0;
      for (std::string_view w = word(line, word_at); !w.empty(); w = word(line, word_at), ++k) {
        // v, v/vt, v//vn or v/vt/vn
        const std::size_t s1 = w.find('/');
        const std::size_t s2 = s1 == std::string_view::npos ? s1 : w.find('/', s1 + 1);
        const long v = resolve(w.substr(0, s1), at.positions);
        if (v < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing vertex");
        Corner corner{std::uint32_t(v), kNone, kNone};
        if (s1 != std::string_view::npos) {
          const std::string_view t = w.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
          const long vt = t.empty() ? 0 : resolve(t, at.texcoords);
          if (vt < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing texture coordinate");
          if (!t.empty()) corner.vt = std::uint32_t(vt);
          if (t.empty() && s2 == std::string_view::npos) throw bad(w, "face corner '" + std::string(w) + "' is incomplete");
        }
        if (s2 != std::string_view::npos) {
          const long vn = resolve(w.substr(s2 + 1), at.normals);
          if (vn < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing normal");
          corner.vn = std::uint32_t(vn);
        }
        c.corners.push_back(corner);
        c.all_vt &= corner.vt != kNone;
        c.all_vn &= corner.vn != kNone;
      }
      if (k < 3) throw bad(kw, "a face needs at least three corners");
      c.sizes.push_back(std::uint32_t(k));
    }
  });
  if (at.positions != cur.end.positions || at.normals != cur.end.normals || at.texcoords != cur.end.texcoords)
    throw std::logic_error("the OBJ reader's counting and reading passes disagree");
}

// Chunks of about this many bytes, cut at line ends: the split never depends on the thread
// count, so neither does anything read.
constexpr std::size_t kChunkBytes = std::size_t(1) << 20;

// map_Kd of the first used material, found through the mtllib files (relative to the OBJ)
// named before the first usemtl.
std::string texture_of(const std::string& path, const std::vector<Chunk>& chunks) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string_view> libraries;
  std::string_view used;
  for (const Chunk& c : chunks) {
    libraries.insert(libraries.end(), c.libraries.begin(), c.libraries.end());
    if (c.uses_material) {
      used = c.used;
      break;
    }
  }
  for (const std::string_view lib : libraries) {
    const std::filesystem::path mtl = folder / std::string(lib);
    std::ifstream in(mtl, std::ios::binary);
    std::string line_text;
    bool inside = false;
    while (std::getline(in, line_text)) {
      std::string_view line(line_text);
      std::size_t at;
      const std::string_view kw = statement(line, at);
      if (kw == "newmtl") inside = used.empty() || rest_of(line, at) == used;
      else if (inside && kw == "map_Kd") {
        // Options (-s 1 1 1, -clamp on, ...) come first: the file name is the last word.
        const std::string_view value = rest_of(line, at);
        const std::size_t space = value.find_last_of(" \t");
        const std::string_view file = space == std::string_view::npos ? value : value.substr(space + 1);
        if (!file.empty()) return (mtl.parent_path() / std::string(file)).string();
      }
    }
  }
  return {};
}

bool usable_normal(const vec3& n) {
  const double len = glm::length(n);
  return len > 0 && std::isfinite(len);
}

}  // namespace

Mesh read_obj(const std::string& path, std::string* texture_file) {
  const MappedFile file(path, "OBJ");
  const std::string_view text = file.text();
  std::vector<Chunk> chunks;
  for (std::string_view rest(text); !rest.empty();) {
    const std::size_t newline = rest.size() <= kChunkBytes ? std::string_view::npos : rest.find('\n', kChunkBytes);
    const std::size_t end = newline == std::string_view::npos ? rest.size() : newline + 1;
    chunks.emplace_back().text = rest.substr(0, end);
    rest.remove_prefix(end);
  }
  // What every chunk holds, then what comes before each; the vertex arrays sized once and
  // every chunk read, its vertices straight into their place. The first error in the file's
  // order is the one reported, as a sequential read would stop at it.
  parallel_for(chunks.size(), 0, [&](std::size_t i) { count(chunks[i]); });
  if (texture_file) *texture_file = texture_of(path, chunks);
  Counts total;
  for (Chunk& c : chunks) {
    c.before = total;
    total.lines += c.count.lines, total.positions += c.count.positions, total.normals += c.count.normals;
    total.texcoords += c.count.texcoords;
  }
  // Indices are 32-bit, and kNone is none.
  const char* too_large = "the OBJ file is too large (over 4294967294 vertices or face corners)";
  for (long n : {total.positions, total.normals, total.texcoords})
    if (n >= long(kNone)) throw IoError(too_large, SourceLoc{path});
  // The large arrays on 2 MB pages (core/huge_pages.h), then sized.
  Mesh m;
  UninitVector<vec3> normals;
  UninitVector<vec2> texcoords;
  reserve_huge(m.positions, std::size_t(total.positions));
  reserve_huge(normals, std::size_t(total.normals));
  reserve_huge(texcoords, std::size_t(total.texcoords));
  m.positions.resize(std::size_t(total.positions));
  normals.resize(std::size_t(total.normals));
  texcoords.resize(std::size_t(total.texcoords));
  const Arrays out{m.positions.data(), normals.data(), texcoords.data()};
  parallel_for(chunks.size(), 0, [&](std::size_t i) {
    try {
      read_chunk(chunks[i], path, out);
    } catch (...) {
      chunks[i].error = std::current_exception();
    }
  });
  for (const Chunk& c : chunks)
    if (c.error) std::rethrow_exception(c.error);
  for (Chunk& c : chunks) {
    c.before.faces = total.faces, c.before.corners = total.corners;
    total.faces += c.count.faces = long(c.sizes.size());
    total.corners += c.count.corners = long(c.corners.size());
  }
  if (total.corners >= long(kNone)) throw IoError(too_large, SourceLoc{path});

  // Normals are kept when every corner names a usable one; texture coordinates when every
  // corner names one.
  const bool any = total.corners > 0;
  bool keep_normals = any && std::all_of(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.all_vn; });
  const bool keep_uvs = any && std::all_of(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.all_vt; });
  if (keep_normals) {
    std::atomic<bool> all_usable{true};
    parallel_ranges(normals.size(), [&](std::size_t b, std::size_t e) {
      if (!std::all_of(normals.begin() + long(b), normals.begin() + long(e), usable_normal)) all_usable = false;
    });
    // Some normal is not: those that no corner names do not matter.
    if (!all_usable)
      keep_normals = std::all_of(chunks.begin(), chunks.end(), [&](const Chunk& c) {
        return std::all_of(c.corners.begin(), c.corners.end(), [&](const Corner& k) { return usable_normal(normals[k.vn]); });
      });
  }

  // A corner's index is its vertex's, but when normals or texture coordinates are kept, each
  // vertex keeps its place with the normal and texture coordinates of its first corner; every
  // other pair it is used with (a hard edge, a texture seam) makes a new vertex at the end, in
  // the order of the corners. A vertex no face uses gets +z and (0, 0) (never drawn).
  if (keep_normals || keep_uvs) {
    const std::size_t vertices = m.positions.size();
    // The first corner of each vertex: the least number over all corners naming it, so it is
    // the same whatever order the threads take the chunks in. A chunk's corners come in
    // order, so each chunk tries to claim a vertex about once.
    UninitVector<std::uint32_t> first;
    reserve_huge(first, vertices);
    first.resize(vertices);
    parallel_ranges(vertices, [&](std::size_t b, std::size_t e) { std::fill(first.begin() + long(b), first.begin() + long(e), kNone); });
    parallel_for(chunks.size(), 0, [&](std::size_t k) {
      const Chunk& c = chunks[k];
      for (std::size_t i = 0; i < c.corners.size(); ++i) {
        const auto number = std::uint32_t(std::size_t(c.before.corners) + i);
        std::atomic_ref<std::uint32_t> f(first[c.corners[i].v]);
        std::uint32_t seen = f.load(std::memory_order_relaxed);
        while (number < seen && !f.compare_exchange_weak(seen, number, std::memory_order_relaxed)) {
        }
      }
    });
    auto key = [&](const Corner& c) { return CornerKey{c.v, keep_uvs ? c.vt : kNone, keep_normals ? c.vn : kNone}; };
    // Each vertex's normal and texture coordinates, from its first corner.
    UninitVector<CornerKey> claimed;
    reserve_huge(claimed, vertices);
    claimed.resize(vertices);
    if (keep_normals) reserve_huge(m.normals, vertices), m.normals.assign(vertices, vec3(0, 0, 1));
    if (keep_uvs) reserve_huge(m.uvs, vertices), m.uvs.assign(vertices, vec2(0));
    parallel_for(chunks.size(), 0, [&](std::size_t k) {
      const Chunk& c = chunks[k];
      for (std::size_t i = 0; i < c.corners.size(); ++i) {
        const Corner& corner = c.corners[i];
        if (first[corner.v] != std::size_t(c.before.corners) + i) continue;
        claimed[corner.v] = key(corner);
        if (keep_normals) m.normals[corner.v] = glm::normalize(normals[corner.vn]);
        if (keep_uvs) m.uvs[corner.v] = texcoords[corner.vt];
      }
    });
    parallel_for(chunks.size(), 0, [&](std::size_t k) {
      Chunk& c = chunks[k];
      for (std::size_t i = 0; i < c.corners.size(); ++i)
        if (!(key(c.corners[i]) == claimed[c.corners[i].v])) c.extras.push_back(i);
    });
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> extra;  // (v, vt, vn) -> the new vertex
    for (Chunk& c : chunks)
      for (const std::size_t i : c.extras) {
        const CornerKey k = key(c.corners[i]);
        auto [it, added] = extra.try_emplace(k, std::uint32_t(m.positions.size()));
        if (added) {
          m.positions.push_back(m.positions[k.v]);
          if (keep_normals) m.normals.push_back(glm::normalize(normals[k.vn]));
          if (keep_uvs) m.uvs.push_back(texcoords[k.vt]);
        }
        c.corners[i].v = it->second;
      }
  }
  // Each face as a fan, every chunk's faces at their place.
  reserve_huge(m.triangles, std::size_t(total.corners - 2 * total.faces));
  m.triangles.resize(std::size_t(total.corners - 2 * total.faces));
  parallel_for(chunks.size(), 0, [&](std::size_t k) {
    const Chunk& c = chunks[k];
    uvec3* t = m.triangles.data() + (c.before.corners - 2 * c.before.faces);
    std::size_t start = 0;
    for (const std::uint32_t n : c.sizes) {
      for (std::size_t j = 1; j + 1 < n; ++j)
        *t++ = uvec3(c.corners[start].v, c.corners[start + j].v, c.corners[start + j + 1].v);
      start += n;
    }
  });
  return m;
}

}  // namespace r3d
