// A bus that writes every frame it sends and receives to a log in candump's -L format
// ("(seconds.microseconds) interface id#data", CAN FD as "id##<flags>data"), so that a bring-up
// can be replayed with can-utils' canplayer or read next to candump. Host side (cograsp bus up).
#pragma once

#include <cstdio>
#include <string>

#include "hal/can/bus.hpp"

namespace cograsp::hal::can {

// One frame as candump -L writes it, at time_ns (wall clock, ns since the epoch).
std::string candump_line(const Frame& f, const std::string& interface, std::uint64_t time_ns);

class LoggedBus final : public Bus {
 public:
  // `log` stays open for the bus's life (owned by the caller).
  LoggedBus(Bus& inner, std::FILE* log, std::string interface)
      : inner_(&inner), log_(log), interface_(std::move(interface)) {}
  virtual ~LoggedBus() = default;
  bool send(const Frame& f) override;
  bool receive(Frame& f) override;
  long frames() const { return frames_; }

 private:
  void write(const Frame& f, std::uint64_t time_ns);
  Bus* inner_;
  std::FILE* log_;
  std::string interface_;
  long frames_ = 0;
};

}  // namespace cograsp::hal::can
