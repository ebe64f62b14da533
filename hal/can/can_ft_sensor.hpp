// The F/T sensor behind hal::FtSensor over CAN: decodes the sensor node's frames (ft_frames.hpp),
// applies the calibration matrix (counts → N and N m, sensor frame) and the static bias, and reports
// a sample only when it is whole (on classic CAN both frames with the same counter); otherwise the
// last one is repeated with its counter, so the controller sees a stale sensor, not a torn sample.
// Fixed point, no heap: this runs on the controller. The master (cia402_master.hpp) hands it its
// node's frames.
#pragma once

#include "hal/can/ft_frames.hpp"
#include "hal/ft_sensor.hpp"

namespace cograsp::hal::can {

struct FtCalibration {
  using Gain = num::Fixed<24>;                // N or N m per count, ±128
  Gain matrix[6][6];                          // rows fx fy fz mx my mz, columns the six counts
  num::Vec3<FixedFormats::Force> force_bias;  // subtracted after calibration
  num::Vec3<FixedFormats::Torque> moment_bias;
};

class CanFtSensor final : public FtSensor<FixedFormats> {
 public:
  CanFtSensor(std::uint8_t node, bool fd, const FtCalibration& calibration)
      : node_(node), fd_(fd), calibration_(calibration) {}
  virtual ~CanFtSensor() = default;

  std::uint8_t node() const { return node_; }
  // One of this node's TPDOs; false for a malformed one (the master reports it).
  bool on_frame(const Frame& f);
  // At the start of every cycle, after the frames: the sample of this cycle.
  FtSample<FixedFormats> sample() override { return sample_; }
  void begin_cycle();

 private:
  std::uint8_t node_;
  bool fd_;
  FtCalibration calibration_;
  FtCounts counts_{};
  std::uint8_t force_counter_ = 0, moment_counter_ = 0;
  bool got_force_ = false, got_moment_ = false;
  std::uint32_t samples_ = 0;
  FtSample<FixedFormats> sample_{};
};

}  // namespace cograsp::hal::can
