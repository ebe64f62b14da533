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
    for (int j = 0; j < p_.n_joints; ++j) {
      const JointCoefficients& q = s.joints[j];
      for (int i = 0; i < 3; ++i) {
        cp.acceleration.r[i][j] = q.acceleration(e[i].z, e[i].dz);
        cp.jerk.r[i][j] = q.jerk_over_rz(e[i].z, e[i].dz, e[i].ddz);
        cp.torque.r[i][j] = q.torque_linear(e[i].z, e[i].dz);
      }
      cp.acceleration.b[j] = q.acceleration(d.z, d.dz);
      cp.jerk.b[j] = q.jerk_over_rz(d.z, d.dz, d.ddz);
      cp.torque.b[j] = q.torque_linear(d.z, d.dz), cp.torque.c[j] = q.tc, cp.torque_d[j] = q.td;
      cp.torque_slope[j] = torque_line_slope_[j] * std::abs(q.dq);
    }
    cp.power = {{}, s.power_linear(d.z, d.dz), s.pc};
    for (int i = 0; i < 3; ++i) cp.power.r[i] = s.power_linear(e[i].z, e[i].dz);
    cp.power_z = s.pd;
    for (int n = 0; n < p_.n_contacts; ++n) {
      const ContactCoefficients& f = s.contacts[n];
      cp.normal[n] = {{}, f.normal_linear(d.z, d.dz), f.nc};
      cp.tangential1[n] = {{}, f.tangential1_linear(d.z, d.dz), f.tc1};
      cp.tangential2[n] = {{}, f.tangential2_linear(d.z, d.dz), f.tc2};
      for (int i = 0; i < 3; ++i) {
        cp.normal[n].r[i] = f.normal_linear(e[i].z, e[i].dz);
        cp.tangential1[n].r[i] = f.tangential1_linear(e[i].z, e[i].dz);
        cp.tangential2[n].r[i] = f.tangential2_linear(e[i].z, e[i].dz);
      }
      cp.mu[n] = f.mu;
    }
  }
}

void CubicFan::aim(int k, const ZState& from) {
  if (k != k_) enter(k);
  Interval I{-INFINITY, INFINITY};
  for (Checkpoint& cp : checkpoints_) {
    cp.z_a = cp.z.base(from);
    clip_linear(I, cp.z.b, cp.z_a, -INFINITY, cp.z_velocity_limit);
    const Joints acceleration = cp.acceleration.base(from);
    for (int j = 0; j < p_.n_joints; ++j)
      clip_linear(I, cp.acceleration.b[j], acceleration[j], -acceleration_limit_[j], acceleration_limit_[j]);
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
}

bool CubicFan::feasible(double z_end) const {
  if (!(z_end >= bounds_.lo && z_end <= bounds_.hi)) return false;
  for (int c = p_.N_ch; c >= 1; --c) {  // the end first: most end values fail there
    const Checkpoint& x = checkpoints_[c - 1];
    const double z = x.z_a + x.z.b * z_end;
    if (!(z > 0)) return false;
    const double rz = std::sqrt(z);
    // Value minus limit: <= 0 exactly where value <= limit (the difference of two doubles rounds
    // to zero only when they are equal).
    const double jerk_excess = (((x.jerk_a + x.jerk.b * z_end) * rz).abs() - jerk_limit_).maxCoeff();
    if (!(jerk_excess <= 0)) return false;
    const double torque_excess =
        ((x.torque_a + x.torque.b * z_end + x.torque_d * rz).abs() - (torque_at_rest_ - x.torque_slope * rz))
            .maxCoeff();
    if (!(torque_excess <= 0) && !torque_holds_on_its_curve(c, z_end, rz)) return false;
    if (p_.has_power) {
      const double P = (x.power_a + x.power.b * z_end) * rz + x.power_z * z;
      if (!(P >= p_.power_min && P <= p_.power_max)) return false;
    }
    for (int n = 0; n < p_.n_contacts; ++n) {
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
