#include "r3d/io/off_io.h"

#include "r3d/core/error.h"

#include "r3d/io/mapped_file.h"
#include "r3d/io/number_text.h"

#include <sstream>
#include <string_view>

namespace r3d {
namespace {

// The 1-based column of word k (0-based) of a line; past the end when it has fewer words.
int word_column(std::string_view line, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0;; ++i) {
    at = line.find_first_not_of(" \t\r", at);
    if (at == std::string::npos) return int(line.size()) + 1;
    if (i == k) return int(at) + 1;
    at = line.find_first_of(" \t\r", at);
    if (at == std::string::npos) return int(line.size()) + 1;
  }
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// The common lines read without a string stream: "x y z ..." and "k i0 i1 ...", numbers as
// short decimals (parse_double's fast path) and indices as plain digits. False, with nothing
// read, for anything else, which the stream then reads exactly as before (or reports). Both
// round correctly (strtod, from_chars), so they give the same doubles.
struct FastLine {
  const char* p;
  const char* end;
  void skip() {
    while (p < end && is_blank(*p)) ++p;
  }
  bool number(double& x) {
    skip();
    const char* q = p + (p < end && *p == '-');
    const char* digits = q;
    while (q < end && ((*q >= '0' && *q <= '9') || *q == '.')) ++q;
    if (q == digits || q - digits > 40 || (q < end && !is_blank(*q))) return false;
    const char* after = parse_double(p, q, x);
    if (after != q) return false;
    p = q;
    return true;
  }
  bool count(long& i) {
    skip();
    const char* q = p;
    long v = 0;
    while (q < end && *q >= '0' && *q <= '9' && q - p < 10) v = v * 10 + (*q++ - '0');
    if (q == p || (q < end && !is_blank(*q))) return false;
    p = q;
    i = v;
    return true;
  }
};

}  // namespace

Mesh read_off(const std::string& path) {
  const MappedFile file(path, "OFF");
  // The lines that carry data: comments and blank lines dropped.
  std::vector<std::string_view> lines;
  std::vector<int> numbers;
  std::string_view rest = file.text();
  for (int n = 1; !rest.empty(); ++n) {
    const std::size_t eol = rest.find('\n');
    std::string_view line = rest.substr(0, eol);
    rest.remove_prefix(eol == std::string_view::npos ? rest.size() : eol + 1);
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    lines.push_back(line);
    numbers.push_back(n);
  }
  // At data line i, word k.
  auto bad = [&](std::size_t i, const std::string& what, std::size_t k = 0) {
    if (i >= numbers.size()) return IoError(what, SourceLoc{path});
    return IoError(what, SourceLoc{path, numbers[i], word_column(lines[i], k)});
  };
  if (lines.empty()) throw bad(0, "empty OFF file");
  std::istringstream head{std::string(lines[0])};
  std::string magic;
  head >> magic;
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0 || magic.find('4') != std::string::npos ||
      magic.find("n") != std::string::npos)
    throw bad(0, "not an OFF file (header '" + magic + "')");
  std::size_t at = 0;
  long nv = -1, nf = -1;
  if (!(head >> nv >> nf)) {  // counts on the next line
    std::istringstream counts(lines.size() > 1 ? std::string(lines[1]) : "");
    if (!(counts >> nv >> nf)) throw bad(1, "missing vertex and face counts");
    at = 1;
  }
  // Each vertex and face takes one of the lines after the counts: larger counts are wrong (and
  // never reach an allocation or an index).
  const std::size_t after_counts = lines.size() - 1 - at;
  if (nv < 0 || nf < 0 || std::size_t(nv) > after_counts || std::size_t(nf) > after_counts - std::size_t(nv))
    throw bad(at, "bad vertex or face counts", at == 0 ? 1 : 0);
  Mesh m;
  m.positions.reserve(std::size_t(nv));
  m.triangles.reserve(std::size_t(nf));
  for (long i = 0; i < nv; ++i) {
    const std::string_view line = lines[++at];
    FastLine fast{line.data(), line.data() + line.size()};
    double x, y, z;
    if (fast.number(x) && fast.number(y) && fast.number(z)) {
      m.positions.emplace_back(x, y, z);
      continue;
    }
    std::istringstream s{std::string(line)};
    if (!(s >> x >> y >> z)) throw bad(at, "a vertex needs three numbers");
    m.positions.emplace_back(x, y, z);
  }
  std::vector<std::uint32_t> ring;
  for (long f = 0; f < nf; ++f) {
    const std::string_view line = lines[++at];
    FastLine fast{line.data(), line.data() + line.size()};
    long k = 0, idx = 0;
    bool ok = fast.count(k);
    ring.clear();
    for (long j = 0; ok && j < k; ++j) {
      ok = fast.count(idx) && idx < nv;
      if (ok) ring.push_back(std::uint32_t(idx));
    }
    if (ok) {
      for (std::size_t j = 1; j + 1 < ring.size(); ++j) m.triangles.push_back({ring[0], ring[j], ring[j + 1]});
      continue;
    }
    std::istringstream s{std::string(line)};
    if (!(s >> k) || k < 0) throw bad(at, "a face needs its vertex count");
    ring.clear();
    for (long j = 0; j < k; ++j) {
      long idx;
      if (!(s >> idx) || idx < 0 || idx >= nv) throw bad(at, "bad vertex index in a face", std::size_t(j) + 1);
      ring.push_back(std::uint32_t(idx));
    }
    for (std::size_t j = 1; j + 1 < ring.size(); ++j) m.triangles.push_back({ring[0], ring[j], ring[j + 1]});
  }
  return m;
}

}  // namespace r3d
