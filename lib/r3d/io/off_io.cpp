#include "r3d/io/off_io.h"

#include "r3d/core/error.h"

#include <fstream>
#include <sstream>

namespace r3d {
namespace {

// The 1-based column of word k (0-based) of a line; past the end when it has fewer words.
int word_column(const std::string& line, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0;; ++i) {
    at = line.find_first_not_of(" \t\r", at);
    if (at == std::string::npos) return int(line.size()) + 1;
    if (i == k) return int(at) + 1;
    at = line.find_first_of(" \t\r", at);
    if (at == std::string::npos) return int(line.size()) + 1;
  }
}

}  // namespace

Mesh read_off(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot open the OFF file '" + path + "'", SourceLoc{path});
  // The lines that carry data: comments and blank lines dropped.
  std::vector<std::string> lines;
  std::vector<int> numbers;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    lines.push_back(line);
    numbers.push_back(n);
  }
  // At data line i, word k.
  auto bad = [&](std::size_t i, const std::string& what, std::size_t k = 0) {
    if (i >= numbers.size()) return IoError(what, SourceLoc{path});
    return IoError(what, SourceLoc{path, numbers[i], word_column(lines[i], k)});
  };
  if (lines.empty()) throw bad(0, "empty OFF file");
  std::istringstream head(lines[0]);
  std::string magic;
  head >> magic;
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0 || magic.find('4') != std::string::npos ||
      magic.find("n") != std::string::npos)
    throw bad(0, "not an OFF file (header '" + magic + "')");
  std::size_t at = 0;
  long nv = -1, nf = -1;
  if (!(head >> nv >> nf)) {  // counts on the next line
    std::istringstream counts(lines.size() > 1 ? lines[1] : "");
    if (!(counts >> nv >> nf)) throw bad(1, "missing vertex and face counts");
    at = 1;
  }
  // Each vertex and face takes one of the lines after the counts: larger counts are wrong (and
  // never reach an allocation or an index).
  const std::size_t after_counts = lines.size() - 1 - at;
  if (nv < 0 || nf < 0 || std::size_t(nv) > after_counts || std::size_t(nf) > after_counts - std::size_t(nv))
    throw bad(at, "bad vertex or face counts", at == 0 ? 1 : 0);
  Mesh m;
  for (long i = 0; i < nv; ++i) {
    std::istringstream s(lines[++at]);
    double x, y, z;
    if (!(s >> x >> y >> z)) throw bad(at, "a vertex needs three numbers");
    m.positions.emplace_back(x, y, z);
  }
  for (long f = 0; f < nf; ++f) {
    std::istringstream s(lines[++at]);
    long k;
    if (!(s >> k) || k < 0) throw bad(at, "a face needs its vertex count");
    std::vector<std::uint32_t> ring;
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
