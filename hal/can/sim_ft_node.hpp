// A simulated F/T sensor node on the real frames (ft_frames.hpp): boot-up and heartbeat (every
// 50 ms), NMT, and on every SYNC while operational the wrench it is given, in counts (resolution
// and range of the sensor; an axis beyond the range reads full scale with its saturation bit). A
// fault can be set. Host side.
#pragma once

#include <cstdint>

#include "hal/can/bus.hpp"
#include "hal/can/ft_frames.hpp"

namespace cograsp::hal::can {

struct SimFtParams {
  std::uint8_t node = 20;
  bool fd = false;
  double newton_per_count = 1.0 / 32;  // forces; moments: N m per count
  double newton_metre_per_count = 1.0 / 1000;
};

class SimFtNode {
 public:
  explicit SimFtNode(const SimFtParams& p) : p_(p) {}
  void step(Bus& bus, double dt_s);
  double wrench[6] = {};  // what the sensor feels: fx fy fz [N], mx my mz [N m]
  bool fault = false;

 private:
  SimFtParams p_;
  NmtState nmt_ = NmtState::boot_up;
  bool booted_ = false;
  std::uint8_t counter_ = 0;
  double time_s_ = 0, heartbeat_due_s_ = 0;
};

}  // namespace cograsp::hal::can
