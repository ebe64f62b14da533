// A joint drive as the controller sees it: enable, quick stop, a motor torque command (cyclic
// synchronous torque mode), and motor-side position and velocity feedback with a status. Backends:
// hal/socketcan (CiA 402 over CAN), hal/sim (the SIL plant). The CiA 402 power state machine lives
// in the backend; the controller only asks for enabled or not.
#pragma once

#include <cstdint>

#include "hal/formats.hpp"

namespace cograsp::hal {

enum class DriveStatus : std::uint8_t {
  disabled = 0,       // not switched on (CiA 402: switch on disabled / ready to switch on)
  enabling = 1,       // on its way to operation enabled
  enabled = 2,        // operation enabled: follows the torque command
  quick_stopped = 3,  // quick stop active: the drive brakes on its own
  fault = 4,          // fault or fault reaction active
};

template <class H>
struct DriveFeedback {
  typename H::MotorAngle position;     // motor side, rad
  typename H::MotorVelocity velocity;  // motor side, rad/s
  DriveStatus status;
  bool fresh;                // feedback received for this cycle (false: the last values, repeated)
  std::uint16_t error_code;  // the drive's own (CiA 402 0x603F), 0 if none
};

template <class H>
struct DriveCommand {
  bool enable;
  bool quick_stop;
  typename H::MotorTorque torque;  // motor side, N m
};

template <class H>
class Drive {
 public:
  virtual DriveFeedback<H> feedback() = 0;
  virtual void command(const DriveCommand<H>& c) = 0;

 protected:
  ~Drive() = default;
};

}  // namespace cograsp::hal
