// The phased start of segment.hpp: a jerk ramp from rest to the acceleration a0, then two phases
// of constant path jerk, their durations in a given ratio, that end at σ = h with the speed and
// acceleration asked for.
#include <algorithm>
#include <cmath>

#include "planner_host/planner/bisect_root.hpp"
#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {
namespace {

// After the ramp (speed v1, distance σ1), phases of jerk j2 for τ2 and j3 for τ3 (P = τ2 + τ3)
// reach, linear in the jerks,
//   s̈ = a0 + j2 τ2 + j3 τ3,
//   ṡ = v1 + a0 P + j2 (τ2²/2 + τ2 τ3) + j3 τ3²/2,
//   σ = σ1 + v1 P + a0 P²/2 + j2 (τ2³/6 + τ2² τ3/2 + τ2 τ3²/2) + j3 τ3³/6.
// The first two give j2 and j3 for a P (the determinant is -τ2 τ3 P / 2); the distance they cover
// less h is returned.
struct Phases {
  double v1, sigma1, a0, v_end, a_end, h, split;
  double residual(double P, double& j2, double& j3) const {
    const double t2 = split * P, t3 = P - t2, A = a_end - a0, V = v_end - v1 - a0 * P;
    const double det = -0.5 * t2 * t3 * P;
    j2 = (0.5 * t3 * t3 * A - t3 * V) / det;
    j3 = (t2 * V - (0.5 * t2 * t2 + t2 * t3) * A) / det;
    return sigma1 + P * (v1 + 0.5 * a0 * P) + j2 * t2 * (t2 * t2 / 6 + 0.5 * t2 * t3 + 0.5 * t3 * t3) +
           j3 * t3 * t3 * t3 / 6 - h;
  }
};

}  // namespace

bool Segment::phased_start(const ZState& end, double h, double jerk, double a0, double split, Segment& out) {
  if (!(end.z > 0 && jerk > 0 && a0 > 0 && h > 0 && split > 0 && split < 1)) return false;
  const double t1 = a0 / jerk;
  const Phases f{0.5 * a0 * t1, a0 * t1 * t1 / 6, a0, std::sqrt(end.z), 0.5 * end.dz, h, split};
  if (!(f.sigma1 < h) || !(f.v1 < f.v_end)) return false;
  // The phases' distance falls from +inf (P -> 0: jerks without bound) through h as P grows: the
  // first root is the fastest such start. Scanned over P up to 20 h / ṡ_end, then bisected.
  double j2 = 0, j3 = 0;
  constexpr int n = 200;
  const double t_lo = 1e-3 * h / f.v_end, ratio = std::pow(2e4, 1.0 / n);
  double lo = t_lo, r_lo = f.residual(lo, j2, j3);
  for (int i = 1; i <= n; ++i) {
    const double hi = lo * ratio, r_hi = f.residual(hi, j2, j3);
    if ((r_lo > 0) != (r_hi > 0)) {
      const double P = bisect_root([&](double x) { return f.residual(x, j2, j3); }, lo, hi, r_lo);
      const double t2 = split * P, t3 = P - t2;
      f.residual(P, j2, j3);
      Segment s;
      s.shape_ = Shape::start;
      s.phased_ = true;
      s.h_ = h;
      s.jerk_ = jerk, s.t1_ = t1, s.sigma1_ = f.sigma1, s.v1_ = f.v1;
      s.c_ = {j2, j3, t2, t3};
      JerkPhases after_ramp(f.v1, a0);  // the ramp's speed grows from rest
      after_ramp.add(j2, t2);
      after_ramp.add(j3, t3);
      if (!(after_ramp.lowest_speed() > 0)) return false;
      s.T_ = t1 + P;
      out = s;
      return true;
    }
    lo = hi, r_lo = r_hi;
  }
  return false;
}

}  // namespace cograsp::planner
