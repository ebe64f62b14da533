// A CAN bus over Linux SocketCAN: a raw socket (CAN_RAW) bound to one interface, classic and, when
// asked, CAN FD frames, non-blocking, with the kernel's receive timestamps and its error frames
// (bus off, error passive, lost arbitration...) delivered as frames with `error` set.
#pragma once

#include <string>

#include "hal/can/bus.hpp"

namespace cograsp::hal::can {

class SocketCanBus final : public Bus {
 public:
  // Throws std::runtime_error naming the interface when it cannot be opened (no such interface,
  // no CAN support in the kernel, CAN FD asked of a classic interface).
  SocketCanBus(const std::string& interface, bool fd);
  virtual ~SocketCanBus();
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  bool send(const Frame& f) override;
  bool receive(Frame& f) override;
  const std::string& interface() const { return interface_; }

 private:
  std::string interface_;
  int socket_ = -1;
  bool fd_ = false;
};

}  // namespace cograsp::hal::can
