// The number formats at the hardware interface: motor-side angle, velocity and torque of a drive,
// force and moment of an F/T sensor. Fixed point for the controller image; double for the host
// reference instantiation of the same controller.
#pragma once

#include "firmware/num/fixed.hpp"

namespace cograsp::hal {

struct FixedFormats {
  using MotorAngle = num::Fixed<20>;     // ±2048 rad (±326 motor turns), 9.5e-7 rad
  using MotorVelocity = num::Fixed<16>;  // ±32768 rad/s, 1.5e-5 rad/s
  using MotorTorque = num::Fixed<16>;    // ±32768 N m, 1.5e-5 N m
  using Force = num::Fixed<15>;          // ±65536 N, 3.1e-5 N
  using Torque = num::Fixed<16>;         // ±32768 N m, 1.5e-5 N m
};

struct DoubleFormats {
  using MotorAngle = double;
  using MotorVelocity = double;
  using MotorTorque = double;
  using Force = double;
  using Torque = double;
};

}  // namespace cograsp::hal
