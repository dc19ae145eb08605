// Large buffers on 2 MB pages. Fresh memory costs a page fault per page; on the 2-core VM that
// is 0.64 ms per MB with 4 KB pages against 0.09 ms with 2 MB ones (100 MB touched, measured),
// which for a 1M-triangle mesh's ~100 MB of arrays was a tenth of loading it. Only a hint: the
// kernel may say no (transparent huge pages off), and nothing read or computed changes.
#pragma once

#include <cstddef>

namespace r3d {

// Asks for 2 MB pages over [p, p + bytes) before it is first touched; nothing below 4 MB.
// From 8 MB of whole 2 MB pages on, they are also faulted in, in parallel: the kernel's
// clearing of them is then off the thread that first touches them.
void advise_huge_pages(const void* p, std::size_t bytes);

// v.reserve(n), the new buffer advised for 2 MB pages (before resize() touches it).
template <class Vector>
void reserve_huge(Vector& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace r3d
