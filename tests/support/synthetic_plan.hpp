// Plan signals with a closed form, for the table tests: every component follows
// x(t) = x0 + A·S(t/T) with S the septic smoothstep 35u⁴ - 84u⁵ + 70u⁶ - 20u⁷ (degree 7, at rest
// to third order at both ends), rates (angular velocity) A·S'(t/T)/T. Amplitudes differ per
// component so that a swapped index shows.
#pragma once

#include <cmath>

#include "tables/compiler/plan_signals.hpp"
#include "tables/compiler/table_builder.hpp"

namespace cograsp::test {

// The k-th derivative of S at u in [0, 1].
inline double smoothstep7(double u, int k) {
  const double c[8] = {0, 0, 0, 0, 35, -84, 70, -20};
  double s = 0;
  for (int p = k; p < 8; ++p) {
    double f = 1;
    for (int i = 0; i < k; ++i) f *= (p - i);
    s += c[p] * f * std::pow(u, p - k);
  }
  return s;
}

inline tables::PlanSignals synthetic_signals(int robots, bool contact, double duration_s,
                                             std::uint32_t period_us = 400) {
  tables::PlanSignals p;
  p.robots = robots;
  p.contact = contact;
  p.period_us = period_us;
  const double dt = period_us * 1e-6;
  const std::size_t n = static_cast<std::size_t>(std::llround(duration_s / dt)) + 1;
  const double T = (n - 1) * dt;
  p.plan_samples = n;
  p.samples.assign(n, std::vector<tables::RobotSample>(static_cast<std::size_t>(robots)));
  for (std::size_t i = 0; i < n; ++i) {
    const double u = i * dt / T;
    for (int r = 0; r < robots; ++r)
      for (int s = 0; s < tables::kSignalsPerRobot; ++s)
        for (int c = 0; c < 9; ++c) {
          const double A = (s == 2 ? 0.3 : s >= 7 ? 0.01 : 1.0) * (0.5 + 0.1 * c + 0.05 * r) * (c % 2 ? -1 : 1);
          // Rotation entries stay inside ±1, task inertias positive, penetration offsets millimetres and
          // gear deflections milliradians, as the controller requires.
          const double x0 = s == 4   ? 100.0
                            : s == 2 ? 0.05 * c
                            : s == 7 ? 0.0
                            : s == 8 ? 0.001 * c
                            : s >= 5 ? 1.0 + 0.2 * c
                                     : 0.2 * c;
          const bool rate = s == 3;  // the angular velocity is zero at rest
          for (int k = 0; k < tables::kMaxOrders; ++k) {
            const int d = k + (rate ? 1 : 0);
            double v = A * smoothstep7(u, d) / std::pow(T, d);
            if (k == 0 && !rate) v += x0;
            p.samples[i][r][s][k][c] = v;
          }
        }
  }
  return p;
}

// Knots 1..64 samples apart in no order, to sample 256 (the end of synthetic_signals(.., 0.1024)).
inline tables::TableLayout irregular_layout(int extra_orders) {
  tables::TableLayout l{{0}, extra_orders};
  for (const std::uint32_t gap : {1u, 64u, 2u, 3u, 17u, 1u, 40u, 5u, 63u, 10u, 50u})
    l.knots.push_back(l.knots.back() + gap);
  return l;
}

}  // namespace cograsp::test
