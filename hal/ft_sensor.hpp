// A six-axis force/torque sensor as the controller sees it: the wrench in SI units (scaling,
// calibration matrix and static bias applied by the backend), per-axis saturation flags, an error
// flag and a sample counter that advances with every new measurement.
//
// Sign convention: the wrench the environment exerts on the tool side of the sensor, in the sensor
// frame, moment about the sensor origin (what an F/T sensor between flange and pad reads).
#pragma once

#include <cstdint>

#include "firmware/num/vec3.hpp"
#include "hal/formats.hpp"

namespace cograsp::hal {

template <class H>
struct FtSample {
  num::Vec3<typename H::Force> force;    // N
  num::Vec3<typename H::Torque> moment;  // N m
  std::uint32_t counter;                 // advances by one per new measurement
  std::uint8_t saturated;                // bit i: axis i (fx fy fz mx my mz) at its range
  bool error;                            // the sensor reports a fault
};

template <class H>
class FtSensor {
 public:
  virtual FtSample<H> sample() = 0;

 protected:
  ~FtSensor() = default;
};

}  // namespace cograsp::hal
