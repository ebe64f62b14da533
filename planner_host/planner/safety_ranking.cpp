#include "planner_host/planner/safety_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cograsp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack of the envelope and stopping-distance comparisons: rounding, not a margin.
constexpr double kEnvelopeSlack = 1e-9;
constexpr double kDistanceSlack = 1e-6;
// Samples of the speed along the jerk ramp at which its peak is looked for.
constexpr int kPeakSamples = 8;

}  // namespace

double path_limit(const Problem& p, const Sample& x, double JointLimit::*limit) {
  double L = kInf;
  for (int j = 0; j < p.n_joints; ++j) {
    const double d = std::abs(x.joints[j].dq);
    if (d > 1e-9) L = std::min(L, p.limits[j].*limit / d);
  }
  return L;
}

double rest_path_jerk(const Problem& p, const Sample& x, bool check_jerk) {
  const double limit = check_jerk ? path_limit(p, x, &JointLimit::jerk) : 1e12;
  return std::isfinite(limit) ? limit * (1 - 1e-9) : 0.0;
}

double jerk_limited_stopping_distance(double v, double d, double A, double J) {
  if (d * d / (2 * J) > v) return kInf;
  double dp = std::sqrt(J * v + 0.5 * d * d);  // the peak deceleration without the limit A
  double t2 = 0;
  if (dp > A) {
    dp = std::max(A, d);
    t2 = std::max(0.0, (v - (dp * dp - d * d) / (2 * J) - dp * dp / (2 * J)) / dp);
  }
  const double t1 = (dp - d) / J, t3 = dp / J;
  const double x1 = v * t1 - 0.5 * d * t1 * t1 - J * t1 * t1 * t1 / 6;
  const double v1 = v - d * t1 - 0.5 * J * t1 * t1;
  const double x2 = v1 * t2 - 0.5 * dp * t2 * t2;
  const double v2 = v1 - dp * t2;
  const double x3 = v2 * t3 - 0.5 * dp * t3 * t3 + J * t3 * t3 * t3 / 6;
  return x1 + x2 + x3;
}

SafetyRanking::SafetyRanking(const Problem& p, const std::vector<double>& z_controllable)
    : zc_(z_controllable), h_(p.h()) {
  const int n = static_cast<int>(p.samples.size());
  jerk_.resize(n);
  decel_.resize(n);
  for (int i = 0; i < n; ++i) {
    jerk_[i] = path_limit(p, p.samples[i], &JointLimit::jerk);
    decel_[i] = path_limit(p, p.samples[i], &JointLimit::acceleration);
  }
}

bool SafetyRanking::safe(double s, const ZState& x) const {
  if (zc_.empty()) return true;
  Motion m{s, std::sqrt(std::max(x.z, 0.0)), 0.5 * x.dz};
  const int i = index(s);
  const double J = kSheddingJerkShare * jerk_[i], A = decel_[i];
  if (m.v > 0 && std::isfinite(x.ddz) && !shed_within_next_interval(m, 0.5 * x.ddz * m.v, J, A)) return false;
  return can_come_to_rest(m, J, A);
}

bool SafetyRanking::shed_within_next_interval(Motion& m, double j0, double J, double A) const {
  const double s = m.s, v = m.v, a = m.a;
  // Over the next interval (τ = h / ṡ) the path jerk goes linearly from j0 to -J, so
  // a(t) = a + j0 t - (J + j0) t² / (2 τ). The ramp ends early where a(t) reaches -A, which the
  // shedding then holds: a large jerk limit would otherwise take it far below -A, and the speed with
  // it, and call the switch to braking unsafe an interval early.
  const double tau = h_ / v;
  double t_end = tau;
  {
    const double c2 = -(J + j0) / (2 * tau), c1 = j0, c0 = a + A;
    if (a + j0 * tau + c2 * tau * tau < -A) {
      const double disc = c1 * c1 - 4 * c2 * c0;
      if (disc >= 0 && c2 != 0) {
        const double r = std::sqrt(disc), t1 = (-c1 + r) / (2 * c2), t2 = (-c1 - r) / (2 * c2);
        double t = tau;
        for (const double c : {t1, t2})
          if (c > 0 && c < t) t = c;
        t_end = t;
      }
    }
  }
  auto v_at = [&](double t) { return v + a * t + j0 * t * t / 2 - (J + j0) * t * t * t / (6 * tau); };
  double v_max = v;  // the speed may peak on the way
  for (int n = 1; n <= kPeakSamples; ++n) v_max = std::max(v_max, v_at(t_end * n / kPeakSamples));
  const double t = t_end;
  const double s1 = s + v * t + a * t * t / 2 + j0 * t * t * t / 6 - (J + j0) * t * t * t * t / (24 * tau);
  const double v1 = v_at(t);
  m.a = a + j0 * t - (J + j0) * t * t / (2 * tau);
  if (!(s1 < 1) || !(v1 > 0) || v_max * v_max > envelope(s1) * (1 + kEnvelopeSlack)) return false;
  m.s = s1, m.v = v1;
  return true;
}

bool SafetyRanking::can_come_to_rest(const Motion& m, double J, double A) const {
  const double s = m.s, v = m.v, a = m.a;
  if (a <= 0)
    return v * v <= envelope(s) * (1 + kEnvelopeSlack) &&
           jerk_limited_stopping_distance(v, -a, A, J) <= (1 - s) * (1 + kDistanceSlack);
  // Still accelerating: the speed peaks once the acceleration is shed at J.
  const double tau = a / J;
  const double v_peak = v + a * a / (2 * J);
  const double s_peak = s + v * tau + 0.5 * a * tau * tau - J * tau * tau * tau / 6;
  return s_peak < 1 && v_peak * v_peak <= envelope(s_peak) * (1 + kEnvelopeSlack) &&
         jerk_limited_stopping_distance(v_peak, 0.0, A, J) <= (1 - s_peak) * (1 + kDistanceSlack);
}

int SafetyRanking::index(double s) const {
  return std::clamp(static_cast<int>(std::lround(s * (zc_.size() - 1))), 0, static_cast<int>(zc_.size()) - 1);
}

double SafetyRanking::envelope(double s) const {
  const double x = std::clamp(s, 0.0, 1.0) * (zc_.size() - 1);
  const int i = std::min(static_cast<int>(x), static_cast<int>(zc_.size()) - 2);
  const double f = x - i;
  return (1 - f) * zc_[i] + f * zc_[i + 1];
}

}  // namespace cograsp::planner
