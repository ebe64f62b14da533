// One CAN bus as the master and the simulated nodes see it: send a frame, take the next received
// one, both without blocking. Backends: SocketCAN (raw CAN / CAN FD sockets) and, for tests, an
// in-memory bus.
#pragma once

#include "hal/can/frame.hpp"

namespace cograsp::hal::can {

class Bus {
 public:
  virtual bool send(const Frame& f) = 0;  // false: not sent (queue full, bus off)
  virtual bool receive(Frame& f) = 0;     // false: nothing received
 protected:
  ~Bus() = default;
};

}  // namespace cograsp::hal::can
