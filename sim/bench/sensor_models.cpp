#include "sim/bench/sensor_models.hpp"

#include <cmath>

#include "firmware/num/fixed_host.hpp"

namespace cograsp::sim {
namespace {

using H = hal::FixedFormats;

double quantize(double x, double step) {
  return step * std::nearbyint(x / step);
}

}  // namespace

EncoderModel::EncoderModel(const SensorSettings& settings)
    : settings_(settings), rng_(settings.noise_seed ^ 0x656e636f64657273ULL) {}  // apart from the F/T's

void EncoderModel::sample(const Plant& plant, int r, const double* y, hal::sim::SimDrive (&drives)[6]) {
  const double count_rad = 2 * M_PI / settings_.encoder_counts_per_rev;
  const PlantRobot& pr = plant.setup().robots[r];
  for (int j = 0; j < 6; ++j) {
    const double G = pr.gear_ratio[j];
    // Without noise nothing is drawn: a run without it is the run it always was.
    const double noise = settings_.encoder_noise_counts > 0 ? settings_.encoder_noise_counts * noise_(rng_) : 0.0;
    const double angle = quantize(G * plant.motor_angle(r, j, y) + noise * count_rad, count_rad);
    const double speed = G * plant.motor_velocity(r, j, y);
    drives[j].reading = {num::to_fixed_as<H::MotorAngle>(angle), num::to_fixed_as<H::MotorVelocity>(speed),
                         hal::DriveStatus::disabled, true, 0};
  }
}

FtSensorModel::FtSensorModel(const SensorSettings& settings, double period_s)
    : settings_(settings),
      alpha_(1 - std::exp(-2 * M_PI * settings.ft_filter_hz * period_s)),
      rng_(settings.noise_seed) {}

void FtSensorModel::sample(const Plant& plant, int r, const double* y, std::uint32_t cycle,
                           hal::sim::SimFtSensor& sensor) {
  Vec3 f, m;
  plant.pad_wrench(r, y, f, m);
  filtered_force_[r] += num::scale(alpha_, f - filtered_force_[r]);
  filtered_moment_[r] += num::scale(alpha_, m - filtered_moment_[r]);
  const double gain = 1 + settings_.ft_scale_error;
  f = num::scale(gain, filtered_force_[r]), m = num::scale(gain, filtered_moment_[r]);
  const SensorSettings& s = settings_;
  auto& out = sensor.reading;
  for (int k = 0; k < 3; ++k) {
    out.force[k] = num::to_fixed_as<H::Force>(
        quantize(f[k] + s.ft_bias_N * (k == 0 ? 1 : -0.5) + s.ft_noise_N * noise_(rng_), s.ft_resolution_N));
    out.moment[k] =
        num::to_fixed_as<H::Torque>(quantize(m[k] + 0.01 * s.ft_noise_N * noise_(rng_), 0.01 * s.ft_resolution_N));
  }
  out.counter = cycle;
}

}  // namespace cograsp::sim
