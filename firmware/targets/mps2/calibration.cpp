#include "firmware/targets/mps2/calibration.hpp"

#include "firmware/targets/mps2/systick.hpp"

namespace cograsp::target {
namespace {

// 10,000 instructions (a call and a return around 9,998 no-ops), in a function of its own: no
// literal pool of the caller's could be reached across the block.
__attribute__((noinline)) void ten_thousand_instructions() {
  asm volatile(".rept 9998\n nop\n .endr" ::: "memory");
}

}  // namespace

std::uint32_t ticks_per_10000_instructions() {
  const std::uint32_t t0 = SysTick::now();
  ten_thousand_instructions();
  return SysTick::elapsed(t0, SysTick::now());  // the two reads are in every measurement alike
}

}  // namespace cograsp::target
