// Large host buffers on transparent huge pages. A virtual machine's page faults are dear, and DP3
// touches its whole node grid once: in 4 kB pages that took a sixth of its time (docs/planner.md),
// in 2 MB pages it is a few faults.
#pragma once

#include <cstddef>

namespace cograsp::planner {

// Memory of at least `bytes` on 2 MB pages where the kernel allows it (madvise), else ordinary;
// release it with release_large.
void* allocate_large(std::size_t bytes);
void release_large(void* p, std::size_t bytes) noexcept;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_large(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { release_large(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

}  // namespace cograsp::planner
