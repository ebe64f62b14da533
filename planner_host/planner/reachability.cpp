#include "planner_host/planner/reachability.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::planner {
namespace {

// The admissible z' without jerk limits: a slope below 1e-12 counts as zero, with 1e-9 of slack.
void clip(Interval& I, double k, double m, double lo_b, double hi_b) {
  clip_linear(I, k, m, lo_b, hi_b, 1e-12, 1e-9);
}

}  // namespace

Interval admissible_dz(const Problem& p, const Sample& x, double z) {
  Interval I{-INFINITY, INFINITY};
  const double rz = std::sqrt(std::max(z, 0.0));
  for (int j = 0; j < p.n_joints; ++j) {
    const JointCoefficients& c = x.joints[j];
    const JointLimit& l = p.limits[j];
    if (std::abs(c.dq) * rz > l.velocity * (1 + 1e-12)) return {1, -1};
    clip(I, 0.5 * c.dq, c.ddq * z, -l.acceleration, l.acceleration);
    if (!l.torque.empty()) {
      const double T = l.torque.at(c.dq * rz);
      clip(I, c.a_Q, c.b_Q * z + c.c_Q + c.d_Q * rz, -T, T);
    }
  }
  if (p.has_power && rz > 0) clip(I, x.a_P * rz, x.b_P * z * rz + x.c_P * rz + x.d_P * z, p.power_min, p.power_max);
  for (int i = 0; i < p.n_contacts; ++i) {
    const ContactCoefficients& c = x.contacts[i];
    clip(I, c.a_N, c.b_N * z + c.c_N, p.normal_min, p.normal_max);
    // Cone: A u² + B u + C <= 0.
    const double mu2 = c.mu * c.mu;
    const double tA1 = c.a_T1, tA2 = c.a_T2, tN = c.a_N;
    const double m1 = c.b_T1 * z + c.c_T1, m2 = c.b_T2 * z + c.c_T2, mN = c.b_N * z + c.c_N;
    const double A = tA1 * tA1 + tA2 * tA2 - mu2 * tN * tN;
    const double B = 2 * (tA1 * m1 + tA2 * m2 - mu2 * tN * mN);
    const double C = m1 * m1 + m2 * m2 - mu2 * mN * mN;
    if (A > 1e-12) {
      const double disc = B * B - 4 * A * C;
      if (disc < 0) return {1, -1};
      const double r = std::sqrt(disc);
      I.lo = std::max(I.lo, (-B - r) / (2 * A));
      I.hi = std::min(I.hi, (-B + r) / (2 * A));
    } else if (A > -1e-12) {
      clip(I, B, C, -INFINITY, 0.0);
    }  // A < 0: the feasible set is the outside of two roots; its hull is everything (a relaxation)
  }
  return I;
}

SecondOrderResult solve_second_order(const Problem& p) {
  SecondOrderResult r;
  const int n = static_cast<int>(p.samples.size());
  const double ds = 1.0 / (n - 1);
  std::vector<double> zc(n, 0.0);  // controllable: largest z at sample i from which rest at 1 is reachable
  zc[n - 1] = 0;
  for (int i = n - 2; i >= 0; --i) {
    const Sample& x = p.samples[i];
    const double zv = std::min(p.z_velocity_limit(x), 1e12);
    auto ok = [&](double z) {
      const Interval I = admissible_dz(p, x, z);
      if (I.lo > I.hi) return false;
      // Some u in I keeps z + u ds within [0, zc[i+1]].
      const double need_lo = -z / ds, need_hi = (zc[i + 1] - z) / ds;
      return std::max(I.lo, need_lo) <= std::min(I.hi, need_hi);
    };
    // The largest controllable z: scan down from the velocity limit, then bisect above the first hit.
    const int levels = 256;
    double found = -1, above = zv;
    for (int l = levels; l >= 0; --l) {
      const double z = zv * l / levels;
      if (ok(z)) {
        found = z;
        break;
      }
      above = z;
    }
    if (found < 0) {
      r.infeasible_s = x.s;
      r.cannot_come_to_rest = true;
      return r;
    }
    double lo = found, hi = std::max(above, found);
    for (int it = 0; it < 50 && hi - lo > 1e-12 * (1 + hi); ++it) {
      const double mid = 0.5 * (lo + hi);
      (ok(mid) ? lo : hi) = mid;
    }
    zc[i] = lo;
  }
  r.z_controllable = zc;
  // Forward: greedy largest u.
  r.z.assign(n, 0.0);
  double t = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const Interval I = admissible_dz(p, p.samples[i], r.z[i]);
    const double u = std::min(I.hi, (zc[i + 1] - r.z[i]) / ds);
    r.z[i + 1] = std::clamp(r.z[i] + u * ds, 0.0, zc[i + 1]);
    const double a = std::sqrt(r.z[i]), b = std::sqrt(r.z[i + 1]);
    if (a + b <= 0) {
      r.infeasible_s = p.samples[i].s;
      return r;
    }
    t += 2 * ds / (a + b);  // exact for z linear in s
  }
  r.feasible = true;
  r.duration_s = t;
  return r;
}

}  // namespace cograsp::planner
