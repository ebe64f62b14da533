#include "hal/can/can_ft_sensor.hpp"

namespace cograsp::hal::can {

bool CanFtSensor::on_frame(const Frame& f) {
  if (fd_) {
    if (!decode_ft_fd(f, node_, counts_)) return false;
    force_counter_ = moment_counter_ = counts_.counter;
    got_force_ = got_moment_ = true;
    return true;
  }
  if (f.id == cob::tpdo1 + node_) {
    if (!decode_ft_force(f, node_, counts_, force_counter_)) return false;
    got_force_ = true;
    return true;
  }
  if (!decode_ft_moment(f, node_, counts_, moment_counter_)) return false;
  got_moment_ = true;
  return true;
}

void CanFtSensor::begin_cycle() {
  const bool whole = got_force_ && got_moment_ && force_counter_ == moment_counter_;
  got_force_ = got_moment_ = false;
  if (!whole) return;  // the last sample stands, its counter unchanged
  using Force = FixedFormats::Force;
  using Torque = FixedFormats::Torque;
  num::Wide<24> acc[6];
  for (int r = 0; r < 6; ++r) {
    acc[r] = num::Wide<24>{0};
    for (int c = 0; c < 6; ++c)
      acc[r] = acc[r] + num::Fixed<0>::from_raw(counts_.counts[c]) * calibration_.matrix[r][c];
  }
  for (int i = 0; i < 3; ++i) {
    sample_.force[i] = num::narrow<Force>(acc[i]) - calibration_.force_bias[i];
    sample_.moment[i] = num::narrow<Torque>(acc[3 + i]) - calibration_.moment_bias[i];
  }
  sample_.saturated = counts_.saturated & 0x3F;
  sample_.error = (counts_.status & 0x01) != 0;
  sample_.counter = ++samples_;
}

}  // namespace cograsp::hal::can
