#include "r3d/io/dem_io.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_io.h"
#include "r3d/io/npz_io.h"
#include "r3d/io/quote_word.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

namespace r3d {
namespace {

constexpr double kNoData = std::numeric_limits<double>::quiet_NaN();
// Pixels of an elevation image decoded at most (as floats, every channel: 256 MB of RGBA).
constexpr double kMaxImagePixels = 16e6;

[[noreturn]] void fail(const std::string& path, std::size_t line, std::size_t column, const std::string& msg) {
  throw IoError(msg, SourceLoc{path, int(line), int(column)});
}

std::optional<double> number(const std::string& t) {
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A word of a text file with its 1-based line and column.
struct Word {
  std::string text;
  std::size_t line = 0, column = 0;
};

// Reads whitespace-separated words one at a time, keeping their places.
class Words {
 public:
  explicit Words(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw IoError("cannot open the elevation file '" + path + "'", SourceLoc{path, 0, 0});
  }
  // False at the end of the file.
  bool next(Word& w) {
    for (;;) {
      while (pos_ < line_.size() && std::isspace(static_cast<unsigned char>(line_[pos_]))) ++pos_;
      if (pos_ < line_.size()) break;
      if (!std::getline(in_, line_)) return false;
      ++number_;
      pos_ = 0;
    }
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !std::isspace(static_cast<unsigned char>(line_[pos_]))) ++pos_;
    w = {line_.substr(start, pos_ - start), number_, start + 1};
    return true;
  }
  // Puts a word back (one only).
  void unread(const Word& w) { pending_ = w; }
  bool take(Word& w) {
    if (pending_) {
      w = *pending_;
      pending_.reset();
      return true;
    }
    return next(w);
  }
  std::size_t line() const { return number_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  std::size_t number_ = 0, pos_ = 0;
  std::optional<Word> pending_;
};

HeightGrid read_asc(const std::string& path) {
  Words words(path);
  long ncols = -1, nrows = -1;
  std::optional<double> nodata;
  HeightGrid g;
  Word w;
  // Header lines "key value" until the first word that is a number.
  while (words.take(w)) {
    if (number(w.text)) {
      words.unread(w);
      break;
    }
    const std::string key = lower(w.text);
    Word v;
    if (!words.take(v) || v.line != w.line) fail(path, w.line, w.column, quote_word(w.text) + " needs a value on its line");
    const auto x = number(v.text);
    if (!x) fail(path, v.line, v.column, "the value of " + quote_word(w.text) + " must be a number, not " + quote_word(v.text));
    if (key == "ncols" || key == "nrows") {
      if (*x < 1 || *x != std::floor(*x) || *x > 100000) fail(path, v.line, v.column, w.text + " must be a whole number from 1 to 100000");
      (key == "ncols" ? ncols : nrows) = long(*x);
    } else if (key == "cellsize") {
      if (!(*x > 0)) fail(path, v.line, v.column, "cellsize must be positive");
      g.cellsize = *x;
    } else if (key == "nodata_value") {
      nodata = *x;
    } else if (key != "xllcorner" && key != "yllcorner" && key != "xllcenter" && key != "yllcenter") {
      fail(path, w.line, w.column, "unknown ESRI grid header key " + quote_word(w.text));
    }
  }
  if (ncols < 0 || nrows < 0) fail(path, 1, 1, "an ESRI ASCII grid needs ncols and nrows in its header");
  if (ncols * nrows > 50'000'000) fail(path, 1, 1, "the grid is too large (over 50 million cells)");
  g.columns = int(ncols);
  g.rows = int(nrows);
  // Reserved only up to a million: a header may promise more than the file holds.
  g.z.reserve(std::size_t(std::min<long>(ncols * nrows, 1'000'000)));
  while (g.z.size() < std::size_t(ncols * nrows)) {
    if (!words.take(w))
      fail(path, words.line() + 1, 1, "the file ends after " + std::to_string(g.z.size()) + " of the " +
                                          std::to_string(ncols * nrows) + " values (ncols x nrows)");
    const auto v = number(w.text);
    if (!v) fail(path, w.line, w.column, quote_word(w.text) + " is not a number");
    g.z.push_back(nodata && *v == *nodata ? kNoData : *v);
  }
  if (words.take(w)) fail(path, w.line, w.column, "more values than ncols x nrows (" + std::to_string(ncols * nrows) + ")");
  return g;
}

HeightGrid read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open the elevation file '" + path + "'", SourceLoc{path, 0, 0});
  HeightGrid g;
  std::string line;
  std::size_t number_ = 0;
  while (std::getline(in, line)) {
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    // Commas or semicolons separate cells (empty cells allowed); otherwise whitespace does.
    const bool delimited = line.find_first_of(",;") != std::string::npos;
    std::vector<double> row;
    std::size_t p = 0;
    while (p <= line.size()) {
      std::size_t q = delimited ? line.find_first_of(",;", p) : line.find_first_of(" \t", p);
      if (q == std::string::npos) q = line.size();
      std::string cell = line.substr(p, q - p);
      const std::size_t a = cell.find_first_not_of(" \t\"");
      const std::size_t column = p + 1 + (a == std::string::npos ? 0 : a);
      cell = a == std::string::npos ? std::string() : cell.substr(a, cell.find_last_not_of(" \t\"") - a + 1);
      if (!delimited && cell.empty()) {
        p = q + 1;
        continue;
      }
      const std::string l = lower(cell);
      if (cell.empty() || l == "na" || l == "nan") {
        row.push_back(kNoData);
      } else if (const auto v = number(cell)) {
        row.push_back(*v);
      } else {
        fail(path, number_, column, quote_word(cell) + " is not a number");
      }
      p = q + 1;
    }
    if (g.rows == 0) g.columns = int(row.size());
    else if (int(row.size()) != g.columns)
      fail(path, number_, 1, "this row has " + std::to_string(row.size()) + " values, the first row " + std::to_string(g.columns));
    g.z.insert(g.z.end(), row.begin(), row.end());
    ++g.rows;
  }
  return g;
}

HeightGrid read_picture(const std::string& path) {
  // A few kilobytes of PNG can announce 4000 x 4000 pixels: the size is checked first.
  const ImageSize size = read_image_size(path);
  if (double(size.width) * size.height > kMaxImagePixels)
    fail(path, 1, 1, "the image is " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                         " pixels, over the 16 million an elevation image may have");
  const Image img = read_data_image(path);  // integer codes, no colour decoding
  HeightGrid g;
  g.columns = img.width();
  g.rows = img.height();
  g.z.resize(std::size_t(g.columns) * g.rows);
  const int nc = img.channels();
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.columns; ++x) {
      const float* p = img.pixel(x, y);
      double v = nc >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
      if ((nc == 2 && p[1] == 0) || (nc == 4 && p[3] == 0)) v = kNoData;
      g.z[std::size_t(y) * g.columns + x] = v;
    }
  return g;
}

}  // namespace

bool is_height_grid_path(const std::string& path) {
  const std::string e = lower_extension(path);
  return e == ".asc" || e == ".csv" || e == ".txt" || e == ".png" || e == ".tif" || e == ".tiff" || e == ".pgm" ||
         e == ".npz" || e == ".npy";
}

std::optional<std::pair<int, int>> height_image_size(const std::string& path) {
  const std::string e = lower_extension(path);
  if (!is_height_grid_path(path) || e == ".asc" || e == ".csv" || e == ".txt" || e == ".npz" || e == ".npy")
    return std::nullopt;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;  // read_height_grid says why
  const ImageSize size = read_image_size(path);
  return std::pair{size.height, size.width};
}

HeightGrid read_height_grid(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw IoError("cannot open the elevation file '" + path + "'", SourceLoc{path, 0, 0});
  const std::string e = lower_extension(path);
  if (!is_height_grid_path(path))
    throw IoError("cannot read '" + e + "' elevation files (.asc, .csv and .png heightmaps are supported)", SourceLoc{path, 0, 0});
  HeightGrid g = e == ".asc"                   ? read_asc(path)
                 : (e == ".csv" || e == ".txt") ? read_csv(path)
                 : (e == ".npz" || e == ".npy") ? read_npy_grid(path)
                                                : read_picture(path);
  if (g.rows < 2 || g.columns < 2)
    throw IoError("an elevation grid needs at least 2 rows and 2 columns (this one has " + std::to_string(g.rows) + " x " +
                      std::to_string(g.columns) + ")", SourceLoc{path, 1, 1});
  return g;
}

}  // namespace r3d
