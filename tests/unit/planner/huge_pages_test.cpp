// Large host buffers (huge_pages.hpp): blocks of 2 MB and more start on a 2 MB boundary, so that
// the kernel can back them with huge pages; smaller ones are ordinary; both hold what is written.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "planner_host/planner/huge_pages.hpp"

namespace cograsp::planner {
namespace {

constexpr std::size_t kTwoMb = std::size_t{2} << 20;

TEST(HugePages, LargeBlocksStartOnATwoMegabyteBoundary) {
  for (const std::size_t bytes : {kTwoMb, kTwoMb + 1, 5 * kTwoMb + 12345}) {
    void* p = allocate_large(bytes);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kTwoMb, 0u) << bytes;
    release_large(p, bytes);
  }
}

TEST(HugePages, SmallBlocksAreOrdinaryAndAllHoldTheirValues) {
  // A small block is ordinary: not aligned to 2 MB as a large one is (eight of them by chance: 2^-136).
  std::vector<void*> small;
  bool any_unaligned = false;
  for (int i = 0; i < 8; ++i) {
    small.push_back(allocate_large(64));
    any_unaligned = any_unaligned || reinterpret_cast<std::uintptr_t>(small.back()) % kTwoMb != 0;
  }
  EXPECT_TRUE(any_unaligned);
  for (void* p : small) release_large(p, 64);
  for (const std::size_t n : {std::size_t{10}, 3 * kTwoMb / sizeof(double) + 7}) {
    std::vector<double, HugePageAllocator<double>> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(i);
    double sum = 0;
    for (double x : v) sum += x;
    EXPECT_EQ(sum, static_cast<double>(n) * static_cast<double>(n - 1) / 2);
  }
}

}  // namespace
}  // namespace cograsp::planner
