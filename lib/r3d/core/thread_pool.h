// A pool of worker threads, started on first use and kept, running index-parallel loops.
// Results never depend on the number of threads: work is split into items whose outputs are
// independent, and each item is computed the same way whichever thread takes it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>

namespace r3d {

// Number of threads to use for `requested` (0 = all hardware threads).
unsigned resolve_threads(unsigned requested);

// Calls fn(i) for every i in [0, count) on up to `threads` threads (0 = all), and returns when
// all calls are done. The first exception thrown by fn is rethrown here. A loop started inside
// another one, or while another caller's loop runs, gets threads of its own.
// The caller's CancelToken (core/cancel.h) holds in the workers too, and is checked before
// each item.
void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& fn);

// Calls fn(begin, end) over [0, count) in pieces of `piece` indices, a size that never depends
// on the threads (so neither do the results), on up to `threads` threads (0 = all).
template <class F>
void parallel_ranges(std::size_t count, F&& fn, unsigned threads = 0, std::size_t piece = std::size_t(1) << 16) {
  parallel_for((count + piece - 1) / piece, threads, [&](std::size_t i) { fn(i * piece, std::min(count, (i + 1) * piece)); });
}

}  // namespace r3d
