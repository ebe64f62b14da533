// The sensors of the SIL bench, between the plant and the simulated hal devices: incremental
// encoders on the motor side, and the F/T sensor at each pad with its own low-pass, bias, noise and
// resolution, as a JR3-class sensor presents them.
#pragma once

#include <cstdint>
#include <random>

#include "hal/sim/sim_devices.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {

struct SensorSettings {
  int encoder_counts_per_rev = 1 << 17;
  double encoder_noise_counts = 0;  // standard deviation of the reading before it is rounded to counts
  double ft_noise_N = 0.2;          // standard deviation of the force noise (moment: a hundredth, in N m)
  double ft_bias_N = 1.5;           // constant bias (the tare removes it)
  double ft_scale_error = 0;        // force and moment read (1 + e) times what acts: a calibration error
  double ft_resolution_N = 1.0 / 32;
  double ft_filter_hz = 500;         // the sensor's own first-order low-pass, sampled at the controller rate
  std::uint64_t noise_seed = 12345;  // the noise sequences (F/T, encoders): the same seed, the same run
};

// Robot r's drives read the motor angle (joint angle times gear ratio, with the encoder's noise, to
// whole counts) and speed.
class EncoderModel {
 public:
  explicit EncoderModel(const SensorSettings& settings);
  void sample(const Plant& plant, int r, const double* y, hal::sim::SimDrive (&drives)[6]);

 private:
  SensorSettings settings_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

// Both pads' F/T sensors; one noise sequence, drawn robot by robot, so that a run repeats.
class FtSensorModel {
 public:
  FtSensorModel(const SensorSettings& settings, double period_s);
  void sample(const Plant& plant, int r, const double* y, std::uint32_t cycle, hal::sim::SimFtSensor& sensor);

 private:
  SensorSettings settings_;
  double alpha_;  // the low-pass's step per cycle
  Vec3 filtered_force_[2]{}, filtered_moment_[2]{};
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace cograsp::sim
