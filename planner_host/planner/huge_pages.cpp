#include "planner_host/planner/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace cograsp::planner {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t rounded(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void* allocate_large(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  void* p = std::aligned_alloc(kHugePage, rounded(bytes));
  if (!p) throw std::bad_alloc();
  madvise(p, rounded(bytes), MADV_HUGEPAGE);  // advice only: without it the pages are 4 kB
  return p;
}

void release_large(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePage)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace cograsp::planner
