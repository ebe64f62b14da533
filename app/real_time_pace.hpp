// Real-time pacing of a loop that stands in for a cycle (cograsp can-sim, bus up): sleeps to the
// next period boundary on the monotonic clock; behind schedule it goes on from now rather than
// bursting the missed periods.
#pragma once

#include <time.h>

#include <cstdint>

namespace cograsp::cli {

class RealTimePace {
 public:
  explicit RealTimePace(std::uint32_t period_us) : period_ns_(static_cast<long>(period_us) * 1000) {
    clock_gettime(CLOCK_MONOTONIC, &next_);
  }
  void wait() {
    next_.tv_nsec += period_ns_;
    while (next_.tv_nsec >= 1000000000L) next_.tv_nsec -= 1000000000L, ++next_.tv_sec;
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec > next_.tv_sec || (now.tv_sec == next_.tv_sec && now.tv_nsec > next_.tv_nsec)) next_ = now;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr);
  }

 private:
  long period_ns_;
  timespec next_{};
};

}  // namespace cograsp::cli
