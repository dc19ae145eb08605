#include "r3d/io/obj_io.h"

#include "r3d/core/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <string_view>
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
  long v, vn;  // vn -1: none
};

}  // namespace

Mesh read_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open the OBJ file '" + path + "'", SourceLoc{path});
  std::vector<vec3> positions, normals;
  long texcoords = 0;
  std::vector<Corner> corners;     // every face's corners, one after the other
  std::vector<std::size_t> sizes;  // the number of corners of each face
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    std::string_view line(text);
    // At the word w of the line (an empty w at the line's end).
    auto bad = [&](std::string_view w, const std::string& what) {
      const int column = w.empty() ? int(line.size()) + 1 : int(w.data() - text.data()) + 1;
      return IoError(what, SourceLoc{path, n, column});
    };
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::size_t at = 0;
    const std::string_view kw = word(line, at);
    if (kw == "v" || kw == "vn" || kw == "vt") {
      const int needed = kw == "vt" ? 1 : 3;
      double x[3] = {0, 0, 0};
      for (int k = 0; k < needed; ++k) {
        const std::string_view w = word(line, at);
        if (!parse_number(w, x[k]))
          throw bad(w, "'" + std::string(kw) + "' needs " + std::to_string(needed) + " numbers" +
                    (w.empty() ? "" : ", not '" + std::string(w) + "'"));
      }
      if (kw == "v") positions.emplace_back(x[0], x[1], x[2]);
      else if (kw == "vn") normals.emplace_back(x[0], x[1], x[2]);
      else ++texcoords;
    } else if (kw == "f") {
      std::size_t k = 0;
      for (std::string_view w = word(line, at); !w.empty(); w = word(line, at), ++k) {
        // v, v/vt, v//vn or v/vt/vn
        const std::size_t s1 = w.find('/');
        const std::size_t s2 = s1 == std::string_view::npos ? s1 : w.find('/', s1 + 1);
        Corner c{resolve(w.substr(0, s1), long(positions.size())), -1};
        if (c.v < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing vertex");
        if (s1 != std::string_view::npos) {
          const std::string_view t = w.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
          if (!t.empty() && resolve(t, texcoords) < 0)
            throw bad(w, "face corner '" + std::string(w) + "' names no existing texture coordinate");
          if (t.empty() && s2 == std::string_view::npos) throw bad(w, "face corner '" + std::string(w) + "' is incomplete");
        }
        if (s2 != std::string_view::npos) {
          c.vn = resolve(w.substr(s2 + 1), long(normals.size()));
          if (c.vn < 0) throw bad(w, "face corner '" + std::string(w) + "' names no existing normal");
        }
        corners.push_back(c);
      }
      if (k < 3) throw bad(kw, "a face needs at least three corners");
      sizes.push_back(k);
    }
  }
  if (in.bad()) throw IoError("cannot read the OBJ file '" + path + "'", SourceLoc{path});

  // Normals are kept when every corner names a usable one.
  const bool keep_normals = !corners.empty() && std::all_of(corners.begin(), corners.end(), [&](const Corner& c) {
    if (c.vn < 0) return false;
    const double len = glm::length(normals[std::size_t(c.vn)]);
    return len > 0 && std::isfinite(len);
  });
  Mesh m;
  m.positions = std::move(positions);
  std::vector<std::uint32_t> index(corners.size());
  if (keep_normals) {
    // Each vertex keeps its place with the normal of its first corner; every other normal it is
    // used with makes a new vertex at the end. A vertex no face uses gets +z (never drawn).
    m.normals.assign(m.positions.size(), vec3(0, 0, 1));
    std::vector<long> first_normal(m.positions.size(), -1);
    std::map<std::pair<long, long>, std::uint32_t> extra;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const auto [v, vn] = corners[i];
      const vec3 normal = glm::normalize(normals[std::size_t(vn)]);
      if (first_normal[std::size_t(v)] < 0) {
        first_normal[std::size_t(v)] = vn;
        m.normals[std::size_t(v)] = normal;
      }
      if (first_normal[std::size_t(v)] == vn) {
        index[i] = std::uint32_t(v);
        continue;
      }
      auto [it, added] = extra.try_emplace({v, vn}, std::uint32_t(m.positions.size()));
      if (added) {
        m.positions.push_back(m.positions[std::size_t(v)]);
        m.normals.push_back(normal);
      }
      index[i] = it->second;
    }
  } else {
    for (std::size_t i = 0; i < corners.size(); ++i) index[i] = std::uint32_t(corners[i].v);
  }
  std::size_t start = 0;
  for (std::size_t k : sizes) {
    for (std::size_t j = 1; j + 1 < k; ++j)
      m.triangles.push_back({index[start], index[start + j], index[start + j + 1]});
    start += k;
  }
  return m;
}

}  // namespace r3d
