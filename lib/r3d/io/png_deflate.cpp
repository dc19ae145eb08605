#include "r3d/io/png_deflate.h"

#include "r3d/core/thread_pool.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>

namespace r3d::png_deflate {
namespace {

constexpr std::size_t kWindow = 32768;  // deflate's window: what a group's dictionary can reach
constexpr std::size_t kLongestMatch = 258;

enum Filter : unsigned char { none = 0, sub = 1, up = 2, average = 3, paeth = 4 };

// Paeth's predictor of a byte from its left (a), upper (b) and upper-left (c) neighbours.
inline int paeth_predictor(int a, int b, int c) {
  const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// PNG's filters (specification, section 9) of row `cur` over `prev` into `out`; bpp bytes
// per pixel. The left neighbours of a row's first pixel, and the row above the first row,
// are zeros.
void apply(Filter f, const unsigned char* cur, const unsigned char* prev, std::size_t n, int bpp,
           unsigned char* out) {
  const std::size_t b = std::min<std::size_t>(bpp, n);
  switch (f) {
    case none:
      std::memcpy(out, cur, n);
      return;
    case sub:
      std::memcpy(out, cur, b);
      for (std::size_t i = b; i < n; ++i) out[i] = (unsigned char)(cur[i] - cur[i - bpp]);
      return;
    case up:
      for (std::size_t i = 0; i < n; ++i) out[i] = (unsigned char)(cur[i] - prev[i]);
      return;
    case average:
      for (std::size_t i = 0; i < b; ++i) out[i] = (unsigned char)(cur[i] - (prev[i] >> 1));
      for (std::size_t i = b; i < n; ++i) out[i] = (unsigned char)(cur[i] - ((cur[i - bpp] + prev[i]) >> 1));
      return;
    case paeth:
      for (std::size_t i = 0; i < b; ++i) out[i] = (unsigned char)(cur[i] - prev[i]);
      for (std::size_t i = b; i < n; ++i)
        out[i] = (unsigned char)(cur[i] - paeth_predictor(cur[i - bpp], prev[i], prev[i - bpp]));
      return;
  }
}

// The usual estimate of how well a filtered byte deflates: its magnitude taken as signed
// (small residuals compress well).
inline unsigned magnitude(int residual) {
  const int r = (unsigned char)residual;
  return unsigned(r < 128 ? r : 256 - r);
}

// The estimates of Sub, Up and Paeth over the row in one pass (branch-free: it vectorizes).
void estimate_three(const unsigned char* cur, const unsigned char* prev, std::size_t n, int bpp,
                    std::size_t cost[3]) {
  unsigned s = 0, u = 0, p = 0;
  const std::size_t b = std::min<std::size_t>(bpp, n);
  for (std::size_t i = 0; i < b; ++i) {
    s += magnitude(cur[i]);
    u += magnitude(cur[i] - prev[i]);
  }
  p = u;  // Paeth's predictor is the byte above where there is no left neighbour
  std::size_t sum_s = s, sum_u = u, sum_p = p;
  // Sums of at most 4096 bytes fit in 32 bits with room: added up in blocks.
  for (std::size_t start = b; start < n; start += 4096) {
    const std::size_t stop = std::min(n, start + 4096);
    s = u = p = 0;
    for (std::size_t i = start; i < stop; ++i) {
      const int x = cur[i], a = cur[i - bpp], up_ = prev[i], c = prev[i - bpp];
      s += magnitude(x - a);
      u += magnitude(x - up_);
      p += magnitude(x - paeth_predictor(a, up_, c));
    }
    sum_s += s, sum_u += u, sum_p += p;
  }
  cost[0] = sum_s, cost[1] = sum_u, cost[2] = sum_p;
}

std::size_t cost(const unsigned char* row, std::size_t n) {
  std::size_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += magnitude(row[i]);
  return sum;
}

bool same_rows(const unsigned char* cur, const unsigned char* prev, std::size_t n) {
  return std::memcmp(cur, prev, n) == 0;
}

// Filters one row into out[0] (the filter's byte) and out[1..n]; `scratch` holds n bytes.
void filter_row(Filters choice, const unsigned char* cur, const unsigned char* prev, std::size_t n, int bpp,
                unsigned char* out, unsigned char* scratch) {
  Filter f = choice == Filters::up ? up : paeth;
  if (choice == Filters::sub_up_paeth && same_rows(cur, prev, n)) {
    f = up;  // a row repeating the one above (a flat background): all zeros
  } else if (choice == Filters::sub_up_paeth) {
    std::size_t c[3];
    estimate_three(cur, prev, n, bpp, c);
    // Ties to Up: on flat rows it is the cheapest to undo.
    f = c[1] <= c[0] && c[1] <= c[2] ? up : c[0] <= c[2] ? sub : paeth;
  } else if (choice == Filters::all_five) {
    std::size_t best = ~std::size_t(0);
    for (Filter k : {up, none, sub, average, paeth}) {
      apply(k, cur, prev, n, bpp, scratch);
      const std::size_t c = cost(scratch, n);
      if (c < best) best = c, f = k;
    }
  }
  out[0] = f;
  apply(f, cur, prev, n, bpp, out + 1);
}

void swap_bytes(const unsigned char* in, std::size_t n, unsigned char* out) {
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    out[i] = in[i + 1];
    out[i + 1] = in[i];
  }
}

// Bytes that are all written before they are read: no zero filling (8 MB of a 1080p frame).
struct Bytes {
  std::unique_ptr<unsigned char[]> data;
  std::size_t size = 0;
  void allocate(std::size_t n) {
    data.reset(new unsigned char[n]);
    size = n;
  }
};

// Raw deflate of `data`, primed with `dictionary` (the bytes just before it in the stream),
// ending on a byte boundary (a sync flush) unless it is the stream's last piece.
Bytes deflate_piece(const Bytes& data, const unsigned char* dictionary, std::size_t dictionary_size, bool last,
                    const Settings& settings) {
  z_stream z{};
  if (deflateInit2(&z, settings.level, Z_DEFLATED, -15, 8, settings.run_lengths ? Z_RLE : Z_DEFAULT_STRATEGY) != Z_OK) throw std::bad_alloc();
  if (dictionary_size) deflateSetDictionary(&z, dictionary, uInt(dictionary_size));
  // deflateBound covers the stream's end; the sync flush's empty block needs a few bytes more.
  Bytes out;
  out.allocate(deflateBound(&z, uLong(data.size)) + 64);
  z.next_in = data.data.get();
  z.avail_in = uInt(data.size);
  z.next_out = out.data.get();
  z.avail_out = uInt(out.size);
  const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool complete = last ? rc == Z_STREAM_END : rc == Z_OK && z.avail_in == 0 && z.avail_out > 0;
  out.size -= z.avail_out;
  deflateEnd(&z);
  if (!complete) throw std::bad_alloc();  // the bound is zlib's own: only memory can be short
  return out;
}

}  // namespace

struct Encoder::Group {
  Bytes filtered, deflated;
  std::uint32_t adler = 1;
};

Encoder::Encoder(int width, int height, int channels, int sample_bytes, unsigned threads, const Settings& settings)
    : height_(height),
      row_bytes_(std::size_t(width) * channels * sample_bytes),
      bpp_(channels * sample_bytes),
      swap_(sample_bytes == 2 && std::endian::native == std::endian::little),
      threads_(threads),
      settings_(settings) {
  // A group of at least a window's bytes, so that the next group's dictionary is its own tail.
  settings_.group_bytes = std::max(settings_.group_bytes, kWindow);
  group_rows_ = int(std::max<std::size_t>(1, (settings_.group_bytes + row_bytes_) / (row_bytes_ + 1)));
  last_row_.assign(row_bytes_, 0);
}

Encoder::~Encoder() = default;

void Encoder::add_rows(const unsigned char* rows, int count, std::vector<unsigned char>& out) {
  count = std::min(count, height_ - next_row_);
  if (count <= 0) return;
  const int first = next_row_ - pending_rows_;  // the unfinished group's first row
  const int available = pending_rows_ + count;
  const int end = next_row_ + count;
  // Groups completed: whole ones, and the last group when the image's last row has come.
  const int groups = end == height_ ? (available + group_rows_ - 1) / group_rows_ : available / group_rows_;
  std::vector<const unsigned char*> ptrs(available);
  for (int i = 0; i < pending_rows_; ++i) ptrs[i] = pending_.data() + std::size_t(i) * row_bytes_;
  for (int i = 0; i < count; ++i) ptrs[pending_rows_ + i] = rows + std::size_t(i) * row_bytes_;
  next_row_ = end;
  if (groups > 0) encode_groups(ptrs, first, groups, out);
  // Keep the rows of the group still unfinished.
  const int used = std::min(available, groups * group_rows_);
  std::vector<unsigned char> kept(std::size_t(available - used) * row_bytes_);
  for (int i = used; i < available; ++i) std::memcpy(kept.data() + std::size_t(i - used) * row_bytes_, ptrs[i], row_bytes_);
  pending_.swap(kept);
  pending_rows_ = available - used;
}

void Encoder::encode_groups(const std::vector<const unsigned char*>& rows, int first_row, int groups,
                            std::vector<unsigned char>& out) {
  const std::size_t n = row_bytes_;
  const int count = int(rows.size());
  std::vector<Group> g(groups);
  // Filtering first, every group at once: a group's dictionary is the previous one's output.
  parallel_for(std::size_t(groups), threads_, [&](std::size_t k) {
    const int begin = int(k) * group_rows_, end = std::min(count, begin + group_rows_);
    std::vector<unsigned char> work(4 * n);
    unsigned char *cur_buf = work.data(), *prev_buf = cur_buf + n, *scratch = prev_buf + n;
    const std::vector<unsigned char> zeros(first_row == 0 && begin == 0 ? n : 0);
    const unsigned char* prev = begin > 0 ? rows[begin - 1] : first_row > 0 ? last_row_.data() : zeros.data();
    if (swap_ && (begin > 0 || first_row > 0)) {
      swap_bytes(prev, n, prev_buf);
      prev = prev_buf;
    }
    Group& group = g[k];
    group.filtered.allocate(std::size_t(end - begin) * (n + 1));
    for (int y = begin; y < end; ++y) {
      const unsigned char* cur = rows[y];
      if (swap_) {
        swap_bytes(cur, n, cur_buf);
        cur = cur_buf;
      }
      filter_row(settings_.filters, cur, prev, n, bpp_, group.filtered.data.get() + std::size_t(y - begin) * (n + 1),
                 scratch);
      if (swap_) std::swap(cur_buf, prev_buf);
      prev = cur;
    }
    group.adler = adler32(1, group.filtered.data.get(), uInt(group.filtered.size));
  });
  const bool ends = next_row_ == height_;
  parallel_for(std::size_t(groups), threads_, [&](std::size_t k) {
    const unsigned char* before_end = k > 0 ? g[k - 1].filtered.data.get() + g[k - 1].filtered.size
                                            : dictionary_.data() + dictionary_.size();
    const std::size_t before_size = k > 0 ? g[k - 1].filtered.size : dictionary_.size();
    // Run lengths reach back one byte (zlib would hash a whole window for nothing).
    const std::size_t size = std::min(settings_.run_lengths ? kLongestMatch : kWindow, before_size);
    g[k].deflated = deflate_piece(g[k].filtered, before_end - size, size,
                                  ends && int(k) == groups - 1, settings_);
  });
  if (first_row == 0) {
    // zlib's header: deflate with a 32 KB window, the level's class, the check bits.
    const unsigned cmf = 0x78, level_class = settings_.level <= 1 ? 0 : settings_.level <= 5 ? 1
                                                                    : settings_.level == 6 ? 2 : 3;
    unsigned flg = level_class << 6;
    flg += 31 - (cmf * 256 + flg) % 31;
    out.push_back((unsigned char)cmf);
    out.push_back((unsigned char)flg);
  }
  for (const Group& group : g) {
    out.insert(out.end(), group.deflated.data.get(), group.deflated.data.get() + group.deflated.size);
    adler_ = adler32_combine(adler_, group.adler, z_off_t(group.filtered.size));
  }
  if (ends)
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back((unsigned char)(adler_ >> shift));
  const Bytes& tail = g.back().filtered;
  const std::size_t size = std::min(kWindow, tail.size);
  dictionary_.assign(tail.data.get() + tail.size - size, tail.data.get() + tail.size);
  std::memcpy(last_row_.data(), rows[std::min(count, groups * group_rows_) - 1], n);
}

}  // namespace r3d::png_deflate
