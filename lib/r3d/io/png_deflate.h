// A PNG's image data (the zlib stream its IDAT chunks hold), made in groups of rows that are
// filtered and deflated independently, on several threads. The groups are fixed by the row
// size alone, never by the thread count, and each group's bytes depend only on its rows and
// the rows before it: the stream is the same for any thread count and however the rows are
// handed over (all at once, or band by band in scan-line mode).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace r3d::png_deflate {

// How each row is filtered: the choice per row among several filters costs more time and
// saves bytes (measured in docs/performance.md, "PNG writing").
enum class Filters { up, paeth, sub_up_paeth, all_five };

struct Settings {
  bool run_lengths = true;  // zlib's Z_RLE strategy: matches at distance 1 only (any level but 0)
  int level = 1;            // zlib's compression level (its header says "fastest" for 1)
  Filters filters = Filters::sub_up_paeth;  // the writer's choice
  std::size_t group_bytes = std::size_t(1) << 17;  // filtered bytes a group holds (at least)
};

class Encoder {
 public:
  // An image of `width` x `height` pixels of `channels` samples of `sample_bytes` (1 or 2)
  // bytes, handed over in native byte order (16-bit samples are written big-endian).
  Encoder(int width, int height, int channels, int sample_bytes, unsigned threads,
          const Settings& settings = Settings());
  ~Encoder();

  // The next `count` rows; appends to `out` the zlib bytes of every group they complete
  // (after the last row, the stream's end). Rows of an unfinished group are copied and kept.
  void add_rows(const unsigned char* rows, int count, std::vector<unsigned char>& out);

  int rows_per_group() const { return group_rows_; }
  bool finished() const { return next_row_ == height_; }

 private:
  struct Group;
  void encode_groups(const std::vector<const unsigned char*>& rows, int first_row, int groups,
                     std::vector<unsigned char>& out);

  int height_;
  std::size_t row_bytes_;  // one row's samples, without the filter byte
  int bpp_;                // bytes per pixel, the distance of PNG's Sub filter
  bool swap_;              // 16-bit samples to be swapped into PNG's byte order
  unsigned threads_;
  Settings settings_;
  int group_rows_;
  int next_row_ = 0;                      // rows handed over so far
  int pending_rows_ = 0;                  // of those, rows of the unfinished group, in pending_
  std::vector<unsigned char> pending_;
  std::vector<unsigned char> last_row_;   // the last row of the previous group, as handed over
  std::vector<unsigned char> dictionary_; // the previous group's last 32 KB of filtered bytes
  std::uint32_t adler_ = 1;               // of all filtered bytes so far
};

}  // namespace r3d::png_deflate
