#include "planner_host/planner/cubic_fan.hpp"

#include <cmath>

namespace cograsp::planner {

CubicFan::CubicFan(const Problem& p, bool check_jerk) : p_(p), checkpoints_(p.N_ch) {
  for (int j = 0; j < p.n_joints; ++j) {
    const JointLimit& l = p.limits[j];
    acceleration_limit_[j] = l.acceleration;
    if (check_jerk) jerk_limit_[j] = l.jerk;
    // A hair above the velocity limit, as the bounds keep z under the velocity-limit curve only to
    // rounding; and a hair below the line, which is evaluated with rounding too.
    const TorqueMinorant m = torque_minorant(l.torque, l.velocity * (1 + 1e-9));
    torque_at_rest_[j] = m.at_rest * (1 - 1e-12), torque_line_slope_[j] = m.slope;
  }
}

void CubicFan::enter(int k) {
  k_ = k;
  const double h = p_.h(), h2 = h * h, h3 = h2 * h;
  for (int c = 1; c <= p_.N_ch; ++c) {
    const double x = c * h / p_.N_ch, t3 = x * x * x / h3;
    // The base cubic ends at 0: c3 = -(z + z' h + z'' h² / 2) / h³. Its (z, z', z'') at x per unit
    // of the start state's z, z', z'' (e[0..2]), and the change per unit of the end value (d).
    const std::array<ZState, 3> e{ZState{1 - t3, -3 * x * x / h3, -6 * x / h3},
                                  ZState{x - h * t3, 1 - 3 * x * x / h2, -6 * x / h2},
                                  ZState{0.5 * x * x - 0.5 * h2 * t3, x - 1.5 * x * x / h, 1 - 3 * x / h}};
    const ZState d{t3, 3 * x * x / h3, 6 * x / h3};
    const Sample& s = p_.samples[k * p_.N_ch + c];
    Checkpoint& cp = checkpoints_[c - 1];
    cp.z = {{e[0].z, e[1].z, e[2].z}, d.z, 0.0};
    cp.z_velocity_limit = p_.z_velocity_limit(s);
    cp.acceleration = cp.jerk =
        cp.torque = {{Joints::Zero(), Joints::Zero(), Joints::Zero()}, Joints::Zero(), Joints::Zero()};
    cp.torque_d = cp.torque_slope = Joints::Zero();
    cp.acceleration_signed_limit = Joints::Constant(INFINITY), cp.acceleration_inverse = Joints::Ones();
    cp.flat = false;
    for (int j = 0; j < p_.n_joints; ++j) {
      const JointCoefficients& q = s.joints[j];
      for (int i = 0; i < 3; ++i) {
        cp.acceleration.r[i][j] = q.acceleration(e[i].z, e[i].dz);
        cp.jerk.r[i][j] = q.jerk_over_rz(e[i].z, e[i].dz, e[i].ddz);
        cp.torque.r[i][j] = q.torque_linear(e[i].z, e[i].dz);
      }
      cp.acceleration.b[j] = q.acceleration(d.z, d.dz);
      const double b = cp.acceleration.b[j];
      cp.acceleration_signed_limit[j] = b > 0 ? acceleration_limit_[j] : b < 0 ? -acceleration_limit_[j] : INFINITY;
      cp.acceleration_inverse[j] = b != 0 ? 1 / b : 1.0;
      cp.flat = cp.flat || b == 0;
      cp.jerk.b[j] = q.jerk_over_rz(d.z, d.dz, d.ddz);
      cp.torque.b[j] = q.torque_linear(d.z, d.dz), cp.torque.c[j] = q.c_Q, cp.torque_d[j] = q.d_Q;
      cp.torque_slope[j] = torque_line_slope_[j] * std::abs(q.dq);
    }
    cp.power = {{}, s.power_linear(d.z, d.dz), s.c_P};
    for (int i = 0; i < 3; ++i) cp.power.r[i] = s.power_linear(e[i].z, e[i].dz);
    cp.power_z = s.d_P;
    for (int n = 0; n < p_.n_contacts; ++n) {
      const ContactCoefficients& f = s.contacts[n];
      cp.normal[n] = {{}, f.normal_linear(d.z, d.dz), f.c_N};
      cp.tangential1[n] = {{}, f.tangential1_linear(d.z, d.dz), f.c_T1};
      cp.tangential2[n] = {{}, f.tangential2_linear(d.z, d.dz), f.c_T2};
      for (int i = 0; i < 3; ++i) {
        cp.normal[n].r[i] = f.normal_linear(e[i].z, e[i].dz);
        cp.tangential1[n].r[i] = f.tangential1_linear(e[i].z, e[i].dz);
        cp.tangential2[n].r[i] = f.tangential2_linear(e[i].z, e[i].dz);
      }
      cp.mu[n] = f.mu;
    }
  }
}

void CubicFan::aim(int k, const ZState& from, const Interval& tried) {
  if (k != k_) enter(k);
  Interval I{-INFINITY, INFINITY};
  for (Checkpoint& cp : checkpoints_) {
    cp.z_a = cp.z.base(from);
    clip_linear(I, cp.z.b, cp.z_a, -INFINITY, cp.z_velocity_limit);
    const Joints acceleration = cp.acceleration.base(from);
    I.lo = std::max(I.lo, ((-cp.acceleration_signed_limit - acceleration) * cp.acceleration_inverse).maxCoeff());
    I.hi = std::min(I.hi, ((cp.acceleration_signed_limit - acceleration) * cp.acceleration_inverse).minCoeff());
    if (cp.flat)
      for (int j = 0; j < p_.n_joints; ++j)
        if (cp.acceleration.b[j] == 0 && !(std::abs(acceleration[j]) <= acceleration_limit_[j])) I = {1, -1};
    cp.jerk_a = cp.jerk.base(from);
    cp.torque_a = cp.torque.base(from);
    cp.power_a = cp.power.base(from);
    for (int n = 0; n < p_.n_contacts; ++n) {
      cp.normal_a[n] = cp.normal[n].base(from);
      cp.tangential1_a[n] = cp.tangential1[n].base(from);
      cp.tangential2_a[n] = cp.tangential2[n].base(from);
      clip_linear(I, cp.normal[n].b, cp.normal_a[n], p_.normal_min, p_.normal_max);
    }
  }
  bounds_ = I;
  proven_ = {std::max(I.lo, tried.lo), std::min(I.hi, tried.hi)};
  if (proven_.empty() || !std::isfinite(proven_.lo) || !std::isfinite(proven_.hi)) {
    proven_ = {1, -1};
    return;
  }
  for (Checkpoint& cp : checkpoints_) prove(cp, proven_);
}

// Bounds of each constraint over the end values in W (all affine in z_e but for the factors √z,
// which lie between √z at W's ends): a constraint whose bound holds cannot fail there.
void CubicFan::prove(Checkpoint& x, const Interval& W) const {
  const double z_lo = x.z_a + x.z.b * W.lo, z_hi = x.z_a + x.z.b * W.hi;  // z.b > 0
  if (!(z_lo > 0)) {
    x.jerk_open = x.torque_open = x.power_open = x.cone_open = true;
    return;
  }
  const double r_lo = std::sqrt(z_lo), r_hi = std::sqrt(z_hi);
  // Rounding: the bounds are computed differently from the values, so they keep a margin.
  constexpr double kMargin = 1 - 1e-9;
  const Joints jerk = (x.jerk_a + x.jerk.b * W.lo).abs().max((x.jerk_a + x.jerk.b * W.hi).abs()) * r_hi;
  x.jerk_open = !((jerk - kMargin * jerk_limit_).maxCoeff() <= 0);
  const Joints torque =
      (x.torque_a + x.torque.b * W.lo).abs().max((x.torque_a + x.torque.b * W.hi).abs()) + x.torque_d.abs() * r_hi;
  const Joints line = torque_at_rest_ - (x.torque_slope * r_lo).max(x.torque_slope * r_hi);
  x.torque_open = !((torque - kMargin * line).maxCoeff() <= 0);
  if (p_.has_power) {
    const double m_lo = x.power_a + x.power.b * W.lo, m_hi = x.power_a + x.power.b * W.hi;
    const double P_lo =
        std::min({m_lo * r_lo, m_lo * r_hi, m_hi * r_lo, m_hi * r_hi}) + std::min(x.power_z * z_lo, x.power_z * z_hi);
    const double P_hi =
        std::max({m_lo * r_lo, m_lo * r_hi, m_hi * r_lo, m_hi * r_hi}) + std::max(x.power_z * z_lo, x.power_z * z_hi);
    const double slack = 1e-9 * (std::abs(P_lo) + std::abs(P_hi));
    x.power_open = !(P_lo - slack >= p_.power_min && P_hi + slack <= p_.power_max);
  } else {
    x.power_open = false;
  }
  x.cone_open = false;
  for (int n = 0; n < p_.n_contacts; ++n) {
    auto largest = [&](double a, double b) { return std::max(std::abs(a + b * W.lo), std::abs(a + b * W.hi)); };
    const double t1 = largest(x.tangential1_a[n], x.tangential1[n].b),
                 t2 = largest(x.tangential2_a[n], x.tangential2[n].b);
    const double fN =
        std::max(std::min(x.normal_a[n] + x.normal[n].b * W.lo, x.normal_a[n] + x.normal[n].b * W.hi), 0.0);
    x.cone_open = x.cone_open || !(t1 * t1 + t2 * t2 <= kMargin * x.mu[n] * x.mu[n] * fN * fN);
  }
}

bool CubicFan::feasible(double z_end) const {
  if (!(z_end >= bounds_.lo && z_end <= bounds_.hi)) return false;
  const bool all = !(z_end >= proven_.lo && z_end <= proven_.hi);
  for (int c = p_.N_ch; c >= 1; --c) {  // the end first: most end values fail there
    const Checkpoint& x = checkpoints_[c - 1];
    const double z = x.z_a + x.z.b * z_end;
    if (!(z > 0)) return false;
    const double rz = std::sqrt(z);
    // Value minus limit: <= 0 exactly where value <= limit (the difference of two doubles rounds
    // to zero only when they are equal).
    if (all || x.jerk_open) {
      const double jerk_excess = (((x.jerk_a + x.jerk.b * z_end) * rz).abs() - jerk_limit_).maxCoeff();
      if (!(jerk_excess <= 0)) return false;
    }
    if (all || x.torque_open) {
      const double torque_excess =
          ((x.torque_a + x.torque.b * z_end + x.torque_d * rz).abs() - (torque_at_rest_ - x.torque_slope * rz))
              .maxCoeff();
      if (!(torque_excess <= 0) && !torque_holds_on_its_curve(c, z_end, rz)) return false;
    }
    if (p_.has_power && (all || x.power_open)) {
      const double P = (x.power_a + x.power.b * z_end) * rz + x.power_z * z;
      if (!(P >= p_.power_min && P <= p_.power_max)) return false;
    }
    for (int n = 0; n < p_.n_contacts && (all || x.cone_open); ++n) {
      const double fN = std::max(x.normal_a[n] + x.normal[n].b * z_end, 0.0);
      const double t1 = x.tangential1_a[n] + x.tangential1[n].b * z_end;
      const double t2 = x.tangential2_a[n] + x.tangential2[n].b * z_end;
      if (!(t1 * t1 + t2 * t2 <= x.mu[n] * x.mu[n] * fN * fN)) return false;
    }
  }
  return true;
}

bool CubicFan::torque_holds_on_its_curve(int c, double z_end, double rz) const {
  const Checkpoint& x = checkpoints_[c - 1];
  const Sample& s = p_.samples[k_ * p_.N_ch + c];
  for (int j = 0; j < p_.n_joints; ++j) {
    const double tau = x.torque_a[j] + x.torque.b[j] * z_end + x.torque_d[j] * rz;
    if (std::abs(tau) > p_.limits[j].torque.at(s.joints[j].dq * rz)) return false;
  }
  return true;
}

}  // namespace cograsp::planner
