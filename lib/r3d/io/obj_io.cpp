#include "r3d/io/obj_io.h"

#include "r3d/core/error.h"
#include "r3d/core/thread_pool.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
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
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
  return ec == std::errc() && end == w.data() + w.size();
}

// A corner's number for a list of `count` items so far: 1-based, or negative counting back.
// -1 when it names nothing that exists.
long resolve(std::string_view w, long count) {
  long i = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), i);
  if (ec != std::errc() || end != w.data() + w.size() || i == 0 || i > count || i < -count) return -1;
  return i > 0 ? i - 1 : count + i;
}

struct Corner {
  long v, vt, vn;  // vt, vn -1: none
};

struct CornerKey {
  long v, vt, vn;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    return std::hash<long>()(k.v) ^ (std::hash<long>()(k.vt) * 0x9e3779b97f4a7c15ull) ^ (std::hash<long>()(k.vn) << 21);
  }
};

// What the keyword of a line is, after a '#' comment is cut off: a statement is read only by
// what its first word says, so that the counting pass and the reading pass agree.
std::string_view statement(std::string_view& line, std::size_t& at) {
  if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  at = 0;
  return word(line, at);
}

// A piece of the file, whole lines, and how many lines and v/vn/vt statements come before it.
struct Chunk {
  std::string_view text;
  long first_line = 1;
  long positions = 0, normals = 0, texcoords = 0;  // before the chunk (counts, then offsets)
  // What the chunk reads.
  std::vector<vec3> chunk_positions, chunk_normals;
  std::vector<vec2> chunk_texcoords;
  std::vector<Corner> corners;     // every face's corners, one after the other
  std::vector<std::uint32_t> sizes;  // the number of corners of each face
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

// The counting pass: lines and v/vn/vt statements of a chunk.
void count(Chunk& c) {
  long lines = 0;
  for_each_line(c.text, [&](std::string_view line) {
    ++lines;
    std::size_t at;
    const std::string_view kw = statement(line, at);
    c.positions += kw == "v";
    c.normals += kw == "vn";
    c.texcoords += kw == "vt";
  });
  c.first_line = lines;
}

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
    const auto [q, ec] = std::from_chars(p, end, x);
    if (ec != std::errc() || q == p) return false;
    p = q;
    return at_break();
  }
  // A corner's number, resolved as resolve() does; false where resolve would say -1.
  bool index(long count, long& i) {
    const bool negative = p < end && *p == '-';
    const char* q = p + negative;
    long v = 0;
    const char* digits = q;
    while (q < end && *q >= '0' && *q <= '9' && q - digits < 12) v = v * 10 + (*q++ - '0');
    if (q == digits || (q < end && *q >= '0' && *q <= '9') || v == 0 || v > count) return false;
    p = q;
    i = negative ? count - v : v - 1;
    return true;
  }
};

bool read_fast(std::string_view line, Chunk& c, long& positions, long& normals, long& texcoords) {
  if (line.size() < 2 || !is_space(line[1] == 'n' || line[1] == 't' ? (line.size() > 2 ? line[2] : '#') : line[1]))
    return false;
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
      c.chunk_texcoords.emplace_back(x[0], x[1]);
      ++texcoords;
      return true;
    }
    const bool normal = line[1] == 'n';
    f.p += normal;
    if (!f.number(x[0]) || !f.number(x[1]) || !f.number(x[2])) return false;
    (normal ? c.chunk_normals : c.chunk_positions).emplace_back(x[0], x[1], x[2]);
    ++(normal ? normals : positions);
    return true;
  }
  if (line[0] != 'f' || line[1] == 'n' || line[1] == 't') return false;
  const std::size_t first = c.corners.size();
  std::uint32_t k = 0;
  for (f.skip_space(); f.p < f.end; f.skip_space(), ++k) {
    Corner corner{-1, -1, -1};
    bool ok = f.index(positions, corner.v);
    if (ok && f.p < f.end && *f.p == '/') {
      ++f.p;
      if (f.p < f.end && *f.p != '/') ok = f.index(texcoords, corner.vt);
      else if (f.p == f.end || is_space(*f.p)) ok = false;  // "1/" is the general path's error
      if (ok && f.p < f.end && *f.p == '/') {
        ++f.p;
        ok = f.index(normals, corner.vn);
      }
    }
    if (!ok || !f.at_break()) {
      c.corners.resize(first);
      return false;
    }
    c.corners.push_back(corner);
  }
  if (k < 3) {
    c.corners.resize(first);
    return false;
  }
  c.sizes.push_back(k);
  return true;
}

// The reading pass, with the counts before the chunk known, so that negative corner numbers
// and the check that a corner names something already defined work as in one sequential read.
void read_chunk(Chunk& c, const std::string& path) {
  long n = c.first_line, positions = c.positions, normals = c.normals, texcoords = c.texcoords;
  for_each_line(c.text, [&](std::string_view line) {
    if (read_fast(line, c, positions, normals, texcoords)) {
      ++n;
      return;
    }
    const std::string_view whole = line;
    // At the word w of the line (an empty w at the line's end).
    auto bad = [&](std::string_view w, const std::string& what) {
      const int column = w.empty() ? int(line.size()) + 1 : int(w.data() - whole.data()) + 1;
      return IoError(what, SourceLoc{path, int(n), column});
    };
    std::size_t at;
    const std::string_view kw = statement(line, at);
    if (kw == "v" || kw == "vn" || kw == "vt") {
      const int needed = kw == "vt" ? 1 : 3;
      double x[3] = {0, 0, 0};
      for (int k = 0; k < needed; ++k) {
        const std::string_view w = word(line, at);
        if (!parse_number(w, x[k]))
          throw bad(w, "'" + std::string(kw) + "' needs " + std::to_string(needed) + " numbers" +
                    (w.empty() ? "" : ", not '" + std::string(w) + "'"));
      }
      // vt's v (and w, unused) are optional, but numbers when given.
      for (int k = 1; kw == "vt" && k < 3; ++k) {
        const std::string_view w = word(line, at);
        if (w.empty()) break;
        if (!parse_number(w, x[k])) throw bad(w, "'vt' takes numbers, not '" + std::string(w) + "'");
      }
      if (kw == "v") {
        c.chunk_positions.emplace_back(x[0], x[1], x[2]);
        ++positions;
      } else if (kw == "vn") {
        c.chunk_normals.emplace_back(x[0], x[1], x[2]);
        ++normals;
      } else {
        c.chunk_texcoords.emplace_back(x[0], x[1]);
        ++texcoords;
      }
    } else if (kw == "f") {
      std::uint32_t k = 0;
      for (std::string_view w = word(line, at); !w.empty(); w = word(line, at), ++k) {
        // v, v/vt, v//vn or v/vt/vn
        const std::size_t s1 = w.find('/');
        const std::size_t s2 = s1 == std::string_view::npos ? s1 : w.find('/', s1 + 1);
        Corner corner{resolve(w.substr(0, s1), positions), -1, -1};
        if (corner.v < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing vertex");
        if (s1 != std::string_view::npos) {
          const std::string_view t = w.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
          if (!t.empty() && (corner.vt = resolve(t, texcoords)) < 0)
            throw bad(w, "face corner '" + std::string(w) + "' names no existing texture coordinate");
          if (t.empty() && s2 == std::string_view::npos) throw bad(w, "face corner '" + std::string(w) + "' is incomplete");
        }
        if (s2 != std::string_view::npos) {
          corner.vn = resolve(w.substr(s2 + 1), normals);
          if (corner.vn < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing normal");
        }
        c.corners.push_back(corner);
      }
      if (k < 3) throw bad(kw, "a face needs at least three corners");
      c.sizes.push_back(k);
    }
    ++n;
  });
}

// Moves the chunks' pieces, in order, into one vector.
template <class T>
std::vector<T> joined(std::vector<Chunk>& chunks, std::vector<T> Chunk::*part) {
  std::size_t total = 0;
  for (const Chunk& c : chunks) total += (c.*part).size();
  std::vector<T> out;
  out.reserve(total);
  for (Chunk& c : chunks) {
    out.insert(out.end(), (c.*part).begin(), (c.*part).end());
    std::vector<T>().swap(c.*part);
  }
  return out;
}

// The whole file in memory (one read: the chunks are views into it).
std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open the OBJ file '" + path + "'", SourceLoc{path});
  std::string text;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size > 0) {
    text.resize(std::size_t(size));
    in.seekg(0);
    in.read(text.data(), std::streamsize(text.size()));
  }
  if (in.bad() || (size > 0 && std::size_t(in.gcount()) != text.size()))
    throw IoError("cannot read the OBJ file '" + path + "'", SourceLoc{path});
  return text;
}

// Chunks of about this many bytes, cut at line ends: the split never depends on the thread
// count, so neither does anything read.
constexpr std::size_t kChunkBytes = std::size_t(1) << 20;

// The value of a statement: the rest of the line after its keyword, trimmed.
std::string_view rest_of(std::string_view line, std::size_t at) {
  while (at < line.size() && is_space(line[at])) ++at;
  std::size_t end = line.size();
  while (end > at && is_space(line[end - 1])) --end;
  return line.substr(at, end - at);
}

// map_Kd of the first used material, found through the mtllib files (relative to the OBJ).
std::string texture_of(const std::string& path, std::string_view text) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string> libraries;
  std::string used;
  for_each_line(text, [&](std::string_view line) {
    if (!used.empty()) return;
    std::size_t at;
    const std::string_view kw = statement(line, at);
    if (kw == "mtllib") libraries.emplace_back(rest_of(line, at));
    else if (kw == "usemtl") used = rest_of(line, at);
  });
  for (const std::string& lib : libraries) {
    const std::filesystem::path mtl = folder / lib;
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

}  // namespace

Mesh read_obj(const std::string& path, std::string* texture_file) {
  const std::string text = file_text(path);
  if (texture_file) *texture_file = texture_of(path, text);
  std::vector<Chunk> chunks;
  for (std::string_view rest(text); !rest.empty();) {
    const std::size_t newline = rest.size() <= kChunkBytes ? std::string_view::npos : rest.find('\n', kChunkBytes);
    const std::size_t end = newline == std::string_view::npos ? rest.size() : newline + 1;
    chunks.emplace_back().text = rest.substr(0, end);
    rest.remove_prefix(end);
  }
  // Lines and statements before each chunk, then every chunk read; the first error in the
  // file's order is the one reported, as a sequential read would stop at it.
  parallel_for(chunks.size(), 0, [&](std::size_t i) { count(chunks[i]); });
  long lines = 1, positions_before = 0, normals_before = 0, texcoords_before = 0;
  for (Chunk& c : chunks) {
    const long l = c.first_line, p = c.positions, nn = c.normals, t = c.texcoords;
    c.first_line = lines, c.positions = positions_before, c.normals = normals_before, c.texcoords = texcoords_before;
    lines += l, positions_before += p, normals_before += nn, texcoords_before += t;
  }
  parallel_for(chunks.size(), 0, [&](std::size_t i) {
    try {
      read_chunk(chunks[i], path);
    } catch (...) {
      chunks[i].error = std::current_exception();
    }
  });
  for (const Chunk& c : chunks)
    if (c.error) std::rethrow_exception(c.error);
  std::vector<vec3> positions = joined(chunks, &Chunk::chunk_positions);
  std::vector<vec3> normals = joined(chunks, &Chunk::chunk_normals);
  const std::vector<vec2> texcoords = joined(chunks, &Chunk::chunk_texcoords);
  const std::vector<Corner> corners = joined(chunks, &Chunk::corners);
  const std::vector<std::uint32_t> sizes = joined(chunks, &Chunk::sizes);

  // Normals are kept when every corner names a usable one.
  const bool keep_normals = !corners.empty() && std::all_of(corners.begin(), corners.end(), [&](const Corner& c) {
    if (c.vn < 0) return false;
    const double len = glm::length(normals[std::size_t(c.vn)]);
    return len > 0 && std::isfinite(len);
  });
  const bool keep_uvs = !corners.empty() && std::all_of(corners.begin(), corners.end(), [](const Corner& c) { return c.vt >= 0; });
  Mesh m;
  m.positions = std::move(positions);
  std::vector<std::uint32_t> index(corners.size());
  if (keep_normals || keep_uvs) {
    // Each vertex keeps its place with the normal and texture coordinates of its first corner;
    // every other pair it is used with (a hard edge, a texture seam) makes a new vertex at the
    // end. A vertex no face uses gets +z and (0, 0) (never drawn).
    if (keep_normals) m.normals.assign(m.positions.size(), vec3(0, 0, 1));
    if (keep_uvs) m.uvs.assign(m.positions.size(), vec2(0));
    std::vector<std::pair<long, long>> first(m.positions.size(), {-1, -1});  // (vt, vn) of the first corner
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> extra;  // (v, vt, vn) -> the new vertex
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const long v = corners[i].v, vt = keep_uvs ? corners[i].vt : -1, vn = keep_normals ? corners[i].vn : -1;
      auto& claimed = first[std::size_t(v)];
      if (claimed.first < 0 && claimed.second < 0) {
        claimed = {vt, vn};
        if (keep_normals) m.normals[std::size_t(v)] = glm::normalize(normals[std::size_t(vn)]);
        if (keep_uvs) m.uvs[std::size_t(v)] = texcoords[std::size_t(vt)];
      }
      if (claimed == std::pair<long, long>{vt, vn}) {
        index[i] = std::uint32_t(v);
        continue;
      }
      auto [it, added] = extra.try_emplace(CornerKey{v, vt, vn}, std::uint32_t(m.positions.size()));
      if (added) {
        m.positions.push_back(m.positions[std::size_t(v)]);
        if (keep_normals) m.normals.push_back(glm::normalize(normals[std::size_t(vn)]));
        if (keep_uvs) m.uvs.push_back(texcoords[std::size_t(vt)]);
      }
      index[i] = it->second;
    }
  } else {
    for (std::size_t i = 0; i < corners.size(); ++i) index[i] = std::uint32_t(corners[i].v);
  }
  std::size_t start = 0;
  m.triangles.reserve(corners.size() - 2 * sizes.size());
  for (std::size_t k : sizes) {
    for (std::size_t j = 1; j + 1 < k; ++j)
      m.triangles.push_back({index[start], index[start + j], index[start + j + 1]});
    start += k;
  }
  return m;
}

}  // namespace r3d
