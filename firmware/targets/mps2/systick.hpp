// The Cortex-M SysTick timer as a free-running 24-bit down-counter on the processor clock, for
// timing code in the image. Under qemu -icount the virtual clock advances by a fixed amount per
// instruction, so ticks convert to instructions (calibrated against a block of known length).
#pragma once

#include <cstdint>

namespace cograsp::target {

class SysTick {
 public:
  static constexpr std::uint32_t kMask = 0xFFFFFFu;

  static void start() {
    reg(kReload) = kMask;
    reg(kCurrent) = 0;       // any write clears it; it reloads on the next tick
    reg(kControl) = 0b101u;  // enable, processor clock, no interrupt
  }
  static std::uint32_t now() { return reg(kCurrent); }
  // Ticks from `from` to `to` (it counts down; one wrap at most between the two readings).
  static std::uint32_t elapsed(std::uint32_t from, std::uint32_t to) { return (from - to) & kMask; }

 private:
  static constexpr std::uint32_t kControl = 0xE000E010u, kReload = 0xE000E014u, kCurrent = 0xE000E018u;
  static volatile std::uint32_t& reg(std::uint32_t address) {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
  }
};

}  // namespace cograsp::target
