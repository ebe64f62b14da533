// The paper's Table I limits for the Comau Racer 3 (rad, rad/s, N m), and the accelerations they
// allow: Table I lists no acceleration limits, so the largest acceleration a jerk-limited motion can
// reach within the velocity limit, a = sqrt(q̇_max q⃛_max), stands in for them (with jerk ii)).
#pragma once

#include <array>
#include <cmath>

namespace cograsp::test {

constexpr double kDeg = M_PI / 180.0;
inline const std::array<double, 6> kTable1Velocity{396 * kDeg, 405 * kDeg, 450 * kDeg,
                                                   540 * kDeg, 540 * kDeg, 810 * kDeg};
inline const std::array<double, 6> kTable1Torque{328, 320, 145, 61, 61, 40};
inline const double kTable1JerkModerate = 2.5e5 * kDeg;
inline const double kTable1JerkFast = 1.44e6 * kDeg;

inline std::array<double, 6> table1_acceleration() {
  std::array<double, 6> a{};
  for (int j = 0; j < 6; ++j) a[j] = std::sqrt(kTable1Velocity[j] * kTable1JerkFast);
  return a;
}

}  // namespace cograsp::test
