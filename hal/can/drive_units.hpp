// The drive's units on the bus and the controller's at the interface: encoder increments and
// increments per second (0x6064, 0x606C) into motor-side rad and rad/s (hal::FixedFormats), a motor
// torque into per mille of the rated torque (0x6071, 0x6076). The factors are worked out once, at
// configuration, in integers; every cycle only multiplies, rounds and saturates.
#pragma once

#include <cstdint>

#include "hal/formats.hpp"

namespace cograsp::hal::can {

struct DriveScale {
  std::int64_t counts_to_angle = 0;  // raw angle (and velocity) = counts × this / 2^shift
  int angle_shift = 0;
  std::int64_t torque_to_permille = 0;  // per mille = raw torque × this / 2^torque_shift
  int torque_shift = 0;
};

// 2π × 2^60, rounded.
inline constexpr std::uint64_t kTwoPiQ60 = 7244019458077122842ull;

// counts_per_rev ≥ 1, rated_mNm ≥ 1 (checked by the caller: a drive reporting 0 is refused).
constexpr DriveScale make_drive_scale(std::uint32_t counts_per_rev, std::uint32_t rated_mNm) {
  DriveScale s{};
  // Angle: 2π 2^(F + k) / cpr with F = 20 (MotorAngle) and the largest k ≤ 40 that keeps it < 2^31.
  constexpr int F = FixedFormats::MotorAngle::fraction_bits;
  static_assert(FixedFormats::MotorVelocity::fraction_bits <= F);
  for (int k = 40; k >= 0; --k) {
    const std::uint64_t m = ((kTwoPiQ60 >> (60 - F - k)) + counts_per_rev / 2) / counts_per_rev;
    if (m < (1ull << 31)) {
      s.counts_to_angle = static_cast<std::int64_t>(m), s.angle_shift = k;
      break;
    }
  }
  // Torque: per mille = τ [N m] × 10^6 / rated [mN m] = raw × 10^6 / (rated 2^16).
  constexpr int T = FixedFormats::MotorTorque::fraction_bits;
  for (int k = 30; k >= 0; --k) {
    const std::uint64_t m = ((1000000ull << k) + rated_mNm / 2) / rated_mNm;
    if (m < (1ull << 31)) {
      s.torque_to_permille = static_cast<std::int64_t>(m), s.torque_shift = k + T;
      break;
    }
  }
  return s;
}

constexpr std::int32_t scale_rounded(std::int64_t x, std::int64_t m, int shift) {
  // |x| < 2^32, |m| < 2^31: the product fits 63 bits.
  return num::detail::rescale(x * m, shift);
}

constexpr FixedFormats::MotorAngle angle_of_counts(const DriveScale& s, std::int32_t counts) {
  return FixedFormats::MotorAngle::from_raw(scale_rounded(counts, s.counts_to_angle, s.angle_shift));
}

constexpr FixedFormats::MotorVelocity velocity_of_counts(const DriveScale& s, std::int32_t counts_per_s) {
  constexpr int d = FixedFormats::MotorAngle::fraction_bits - FixedFormats::MotorVelocity::fraction_bits;
  return FixedFormats::MotorVelocity::from_raw(scale_rounded(counts_per_s, s.counts_to_angle, s.angle_shift + d));
}

constexpr std::int16_t permille_of_torque(const DriveScale& s, FixedFormats::MotorTorque t) {
  const std::int32_t p = scale_rounded(t.raw, s.torque_to_permille, s.torque_shift);
  return static_cast<std::int16_t>(p > INT16_MAX ? INT16_MAX : (p < INT16_MIN ? INT16_MIN : p));
}

}  // namespace cograsp::hal::can
