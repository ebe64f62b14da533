// SysTick ticks per 10,000 instructions, measured in the image (under qemu -icount the ratio is
// fixed): the scale from ticks to instructions for the timing reports.
#pragma once

#include <cstdint>

namespace cograsp::target {

std::uint32_t ticks_per_10000_instructions();

}  // namespace cograsp::target
