// The closed-form duration of the time-optimal rest-to-rest motion over a distance L under symmetric
// velocity, acceleration and jerk limits (the seven-segment double-S profile; Biagiotti & Melchiorri,
// "Trajectory Planning for Automatic Machines and Robots", section 3.4, v0 = v1 = 0).
#pragma once

#include <cmath>

namespace cograsp::test {

inline double double_s_duration(double L, double v, double a, double j) {
  double Tj, Ta;
  if (v * j >= a * a) {  // the acceleration limit is reached
    Tj = a / j;
    Ta = Tj + v / a;
  } else {
    Tj = std::sqrt(v / j);
    Ta = 2 * Tj;
  }
  const double Tv = L / v - Ta;
  if (Tv >= 0) return 2 * Ta + Tv;
  // The velocity limit is not reached.
  Tj = a / j;
  const double delta = a * a * a * a / (j * j) + 4 * a * L;
  Ta = (a * a / j + std::sqrt(delta)) / (2 * a);
  if (Ta >= 2 * Tj) return 2 * Ta;
  // Nor the acceleration limit: a pure jerk profile.
  Tj = std::cbrt(L / (2 * j));
  return 4 * Tj;
}

// The same without a jerk limit: the trapezoidal (or triangular) velocity profile.
inline double trapezoid_duration(double L, double v, double a) {
  return v * v / a <= L ? L / v + v / a : 2 * std::sqrt(L / a);
}

}  // namespace cograsp::test
