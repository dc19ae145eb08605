// A std::vector whose resize() leaves new elements uninitialised, for buffers that are
// written in full right after they are sized (often in parallel): value-initialising them
// first would be a serial pass over the whole buffer.
#pragma once

#include <memory>
#include <utility>
#include <vector>

namespace r3d {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U> struct rebind { using other = DefaultInitAllocator<U>; };
  DefaultInitAllocator() = default;
  template <class U> DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  // resize(n) constructs with no arguments: default-initialise (no zeroing) instead.
  template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
  template <class U, class... A> void construct(U* p, A&&... a) { ::new (static_cast<void*>(p)) U(std::forward<A>(a)...); }
};

template <class T>
using UninitVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace r3d
