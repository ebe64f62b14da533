#include "planner_host/planner/jerk_phases.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::planner {

JerkPhases::JerkPhases(double v0, double a0) {
  start_[0] = {0, 0, v0, a0};
}

void JerkPhases::add(double jerk, double duration) {
  if (!(duration > 0) || n_ == kMax) return;
  jerk_[n_] = jerk, duration_[n_] = duration;
  const PathMotion e = within(n_, duration);
  start_[n_ + 1] = {start_[n_].t + duration, e.s, e.v, e.a};
  ++n_;
}

PathMotion JerkPhases::within(int i, double tau) const {
  const Knot& k = start_[i];
  const double j = jerk_[i];
  return {k.s + tau * (k.v + tau * (0.5 * k.a + tau * j / 6)), k.v + tau * (k.a + 0.5 * tau * j), k.a + tau * j, j};
}

PathMotion JerkPhases::at_time(double t) const {
  if (n_ == 0) return motion(start_[0]);
  int i = 0;
  while (i + 1 < n_ && t >= start_[i + 1].t) ++i;
  return within(i, std::clamp(t - start_[i].t, 0.0, duration_[i]));
}

double JerkPhases::time_at(double sigma) const {
  if (n_ == 0) return 0;
  int i = 0;
  while (i + 1 < n_ && sigma >= start_[i + 1].s) ++i;
  // s(τ) increases on the phase (ṡ > 0 inside): Newton, kept inside its bracket by bisection.
  double lo = 0, hi = duration_[i];
  const double span = start_[i + 1].s - start_[i].s;
  double tau = span > 0 ? hi * std::clamp((sigma - start_[i].s) / span, 0.0, 1.0) : 0.0;
  for (int it = 0; it < 60; ++it) {
    const PathMotion m = within(i, tau);
    const double f = m.s - sigma;
    if (std::abs(f) <= 1e-15 * std::max(1.0, std::abs(sigma))) break;
    (f > 0 ? hi : lo) = tau;
    double next = m.v > 0 ? tau - f / m.v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == tau) break;
    tau = next;
  }
  return start_[i].t + tau;
}

double JerkPhases::lowest_speed() const {
  double v = start_[0].v;
  for (int i = 0; i < n_; ++i) {
    v = std::min(v, start_[i + 1].v);
    // ṡ is extreme where s̈ = a + j τ crosses zero inside the phase.
    if (jerk_[i] != 0) {
      const double tau = -start_[i].a / jerk_[i];
      if (tau > 0 && tau < duration_[i]) v = std::min(v, within(i, tau).v);
    }
  }
  return v;
}

}  // namespace cograsp::planner
