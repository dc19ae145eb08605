#include "r3d/core/huge_pages.h"

#include "r3d/core/thread_pool.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>

namespace r3d {

void advise_huge_pages(const void* p, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (bytes < 2 * kHuge) return;
  // The whole 2 MB pages inside the buffer (madvise wants a page-aligned start).
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
#ifdef MADV_HUGEPAGE
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
#ifdef MADV_POPULATE_WRITE
  // The pages faulted in now, 2 MB to a thread: the kernel clears each page it gives, which
  // is most of what fresh memory costs, and the first touch (often a vector's resize, zero
  // filling it on one thread) was where that happened, serially. Only where it pays for
  // waking the threads; a kernel without MADV_POPULATE_WRITE (before 5.14) faults as before.
  constexpr std::uintptr_t kPiece = kHuge;
  if (end > begin && end - begin >= 4 * kPiece)
    parallel_for((end - begin + kPiece - 1) / kPiece, 0, [&](std::size_t i) {
      const std::uintptr_t from = begin + i * kPiece;
      ::madvise(reinterpret_cast<void*>(from), std::min<std::uintptr_t>(kPiece, end - from), MADV_POPULATE_WRITE);
    });
#endif
}

}  // namespace r3d
