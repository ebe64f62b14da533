// The controller's time base: blocks until the next cycle starts and says whether the previous
// cycle ran past its deadline.
#pragma once

#include <cstdint>

namespace cograsp::hal {

struct CycleTiming {
  std::uint32_t cycle;  // index of the cycle about to run
  bool overrun;         // the previous cycle did not finish within its period
};

class CycleClock {
 public:
  virtual CycleTiming wait_for_next_cycle() = 0;

 protected:
  ~CycleClock() = default;
};

}  // namespace cograsp::hal
