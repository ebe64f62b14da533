#include "planner_host/planner/cubic_fan.hpp"

#include <cmath>

namespace cograsp::planner {

CubicFan::CubicFan(const Problem& p, bool check_jerk)
    : p_(p),
      torque_slope_(p.samples.size(), Joints::Zero()),
      z_velocity_limit_(p.samples.size()),
      checkpoints_(p.N_ch) {
  Joints slope = Joints::Zero();
  for (int j = 0; j < p.n_joints; ++j) {
    const JointLimit& l = p.limits[j];
    if (check_jerk) jerk_limit_[j] = l.jerk;
    // A hair above the velocity limit, as the bounds keep z under the velocity-limit curve only to
    // rounding; and a hair below the line, which is evaluated with rounding too.
    const TorqueMinorant m = torque_minorant(l.torque, l.velocity * (1 + 1e-9));
    torque_at_rest_[j] = m.at_rest * (1 - 1e-12), slope[j] = m.slope;
  }
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    z_velocity_limit_[i] = p.z_velocity_limit(p.samples[i]);
    for (int j = 0; j < p.n_joints; ++j) torque_slope_[i][j] = slope[j] * std::abs(p.samples[i].joints[j].dq);
  }
}

void CubicFan::aim(int k, const ZState& from) {
  const double h = p_.h(), h3 = h * h * h;
  // The cubic that ends at z_e = 0, and the change of z, z', z'' per unit of z_e.
  const Segment base = Segment::cubic(from, 0.0, h);
  first_sample_ = k * p_.N_ch;
  Interval I{-INFINITY, INFINITY};
  for (int c = 1; c <= p_.N_ch; ++c) {
    const double x = c * h / p_.N_ch;
    const ZState b = base.at(x), d{x * x * x / h3, 3 * x * x / h3, 6 * x / h3};
    const Sample& s = p_.samples[first_sample_ + c];
    Checkpoint& cp = checkpoints_[c - 1];
    cp.z = {b.z, d.z};
    clip_linear(I, d.z, b.z, -INFINITY, z_velocity_limit_[first_sample_ + c]);
    for (int j = 0; j < p_.n_joints; ++j) {
      const JointCoefficients& q = s.joints[j];
      const double A = p_.limits[j].acceleration;
      clip_linear(I, q.acceleration(d.z, d.dz), q.acceleration(b.z, b.dz), -A, A);
      cp.jerk_a[j] = q.jerk_over_rz(b.z, b.dz, b.ddz), cp.jerk_b[j] = q.jerk_over_rz(d.z, d.dz, d.ddz);
      cp.torque_a[j] = q.torque_linear(b.z, b.dz) + q.tc, cp.torque_b[j] = q.torque_linear(d.z, d.dz);
      cp.torque_d[j] = q.td;
    }
    cp.power = {s.power_linear(b.z, b.dz) + s.pc, s.power_linear(d.z, d.dz)};
    cp.power_z = s.pd;
    for (int i = 0; i < p_.n_contacts; ++i) {
      const ContactCoefficients& f = s.contacts[i];
      cp.normal[i] = {f.normal_linear(b.z, b.dz) + f.nc, f.normal_linear(d.z, d.dz)};
      cp.tangential1[i] = {f.tangential1_linear(b.z, b.dz) + f.tc1, f.tangential1_linear(d.z, d.dz)};
      cp.tangential2[i] = {f.tangential2_linear(b.z, b.dz) + f.tc2, f.tangential2_linear(d.z, d.dz)};
      clip_linear(I, cp.normal[i].b, cp.normal[i].a, p_.normal_min, p_.normal_max);
    }
  }
  bounds_ = I;
}

bool CubicFan::feasible(double z_end) const {
  if (!(z_end >= bounds_.lo && z_end <= bounds_.hi)) return false;
  for (int c = p_.N_ch; c >= 1; --c) {  // the end first: most end values fail there
    const Checkpoint& x = checkpoints_[c - 1];
    const double z = x.z.at(z_end);
    if (!(z > 0)) return false;
    const double rz = std::sqrt(z);
    // Value minus limit: <= 0 exactly where value <= limit (the difference of two doubles rounds
    // to zero only when they are equal).
    const double jerk_excess = (((x.jerk_a + x.jerk_b * z_end) * rz).abs() - jerk_limit_).maxCoeff();
    if (!(jerk_excess <= 0)) return false;
    const double torque_excess = ((x.torque_a + x.torque_b * z_end + x.torque_d * rz).abs() -
                                  (torque_at_rest_ - torque_slope_[first_sample_ + c] * rz))
                                     .maxCoeff();
    if (!(torque_excess <= 0) && !torque_holds_on_its_curve(c, z_end, rz)) return false;
    if (p_.has_power) {
      const double P = x.power.at(z_end) * rz + x.power_z * z;
      if (!(P >= p_.power_min && P <= p_.power_max)) return false;
    }
    for (int i = 0; i < p_.n_contacts; ++i) {
      const double fN = std::max(x.normal[i].at(z_end), 0.0), mu = p_.samples[first_sample_ + c].contacts[i].mu;
      const double t1 = x.tangential1[i].at(z_end), t2 = x.tangential2[i].at(z_end);
      if (!(t1 * t1 + t2 * t2 <= mu * mu * fN * fN)) return false;
    }
  }
  return true;
}

bool CubicFan::torque_holds_on_its_curve(int c, double z_end, double rz) const {
  const Checkpoint& x = checkpoints_[c - 1];
  const Sample& s = p_.samples[first_sample_ + c];
  for (int j = 0; j < p_.n_joints; ++j) {
    const double tau = x.torque_a[j] + x.torque_b[j] * z_end + x.torque_d[j] * rz;
    if (std::abs(tau) > p_.limits[j].torque.at(s.joints[j].dq * rz)) return false;
  }
  return true;
}

}  // namespace cograsp::planner
