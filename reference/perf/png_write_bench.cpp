// The PNG writer's image data (io/png_deflate.h) for each filter choice and zlib level, on
// the pixels of existing PNGs (the gallery, a 1080p render): the bytes of the zlib stream
// summed over the files, and the best of `runs` timings of encoding them all, wall and
// process CPU, on 1 and on `threads` threads (docs/performance.md, "PNG writing").
//     png_write_bench [--runs N] [--threads N] FILE.png...
#include "r3d/image/image.h"
#include "r3d/io/image_io.h"
#include "r3d/io/png_deflate.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace {

struct Pixels {
  int width, height, channels, sample_bytes;
  std::vector<unsigned char> bytes;
};

// The file's own values (8 or 16 bits), as the writer would be handed them.
Pixels load(const std::string& path) {
  const r3d::Image im = r3d::read_data_image(path);
  Pixels p{im.width(), im.height(), im.channels(), 1, {}};
  const std::size_t n = std::size_t(im.width()) * im.height() * im.channels();
  const bool wide = std::any_of(im.data(), im.data() + n, [](float v) { return v > 255; });
  p.sample_bytes = wide ? 2 : 1;
  p.bytes.resize(n * p.sample_bytes);
  for (std::size_t i = 0; i < n; ++i) {
    if (wide)
      reinterpret_cast<unsigned short*>(p.bytes.data())[i] = (unsigned short)im.data()[i];
    else
      p.bytes[i] = (unsigned char)im.data()[i];
  }
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  unsigned threads = 2;
  std::vector<Pixels> images;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc)
      threads = unsigned(std::atoi(argv[++i]));
    else
      images.push_back(load(a));
  }
  if (images.empty()) {
    std::fprintf(stderr, "usage: png_write_bench [--runs N] [--threads N] FILE.png...\n");
    return 2;
  }
  using r3d::png_deflate::Filters;
  const std::pair<Filters, const char*> filters[] = {{Filters::up, "up"},
                                                      {Filters::paeth, "paeth"},
                                                      {Filters::sub_up_paeth, "sub/up/paeth"},
                                                      {Filters::all_five, "all five"}};
  std::printf("%-13s %5s %12s %18s %18s\n", "filters", "level", "bytes", "1 thread wall/cpu",
              (std::to_string(threads) + " threads wall/cpu").c_str());
  const char* only = std::getenv("PNG_BENCH_ONLY");  // e.g. "up:1,sub/up/paeth:4,rle"
  for (const auto& [f, name] : filters)
    for (int level : {0, 1, 2, 3, 4, 5, 6}) {
      r3d::png_deflate::Settings s;
      s.filters = f;
      s.level = level ? level : 1;
      s.run_lengths = level == 0;
      const std::string label = std::string(name) + ":" + (level ? std::to_string(level) : "rle");
      if (only && std::string(",") .append(only).append(",").find("," + label + ",") == std::string::npos) continue;
      std::size_t bytes = 0;
      double best[2][2] = {{1e30, 1e30}, {1e30, 1e30}};
      for (int t = 0; t < 2; ++t)
        for (int r = 0; r < runs; ++r) {
          const auto w0 = std::chrono::steady_clock::now();
          const std::clock_t c0 = std::clock();
          bytes = 0;
          for (const Pixels& p : images) {
            r3d::png_deflate::Encoder e(p.width, p.height, p.channels, p.sample_bytes, t ? threads : 1, s);
            std::vector<unsigned char> out;
            e.add_rows(p.bytes.data(), p.height, out);
            bytes += out.size();
          }
          const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
          const double cpu = 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC;
          best[t][0] = std::min(best[t][0], wall);
          best[t][1] = std::min(best[t][1], cpu);
        }
      std::printf("%-13s %5s %12zu %8.1f/%-9.1f %8.1f/%-9.1f\n", name, level ? std::to_string(level).c_str() : "rle", bytes, best[0][0], best[0][1],
                  best[1][0], best[1][1]);
    }
  return 0;
}
