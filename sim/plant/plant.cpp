#include "sim/plant/plant.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/model/jacobian.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/num/lu_solve.hpp"
#include "firmware/num/scalar_double.hpp"

namespace cograsp::sim {

namespace {

Vec3 load3(const double* y) {
  return {y[0], y[1], y[2]};
}

Mat3 rotation_of_quaternion(const double* q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, yy = q[2] / n, z = q[3] / n;
  return {{{1 - 2 * (yy * yy + z * z), 2 * (x * yy - w * z), 2 * (x * z + w * yy)},
           {2 * (x * yy + w * z), 1 - 2 * (x * x + z * z), 2 * (yy * z - w * x)},
           {2 * (x * z - w * yy), 2 * (yy * z + w * x), 1 - 2 * (x * x + yy * yy)}}};
}

Pose compose(const Pose& a, const Pose& b) {
  return {num::mul<double>(a.rotation, b.rotation), a.origin + a.rotation * b.origin};
}

}  // namespace

Plant::Plant(const PlantSetup& setup) : setup_(setup) {
  for (int r = 0; r < 2; ++r) {
    frictionless_[r] = setup.robots[r].chain;
    for (auto& d : frictionless_[r].drives) {
      d.coulomb_positive = d.coulomb_negative = 0;
      if (setup.elastic_joints) d.rotor_inertia = d.viscous = 0;
    }
  }
}

void Plant::set_joint_torques(const std::array<std::array<double, 6>, 2>& tau, double t) {
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      const double lim = setup_.robots[r].joint_torque_limit[j];
      tau_start_[r][j] = applied_torque(r, j, t);
      tau_[r][j] = std::clamp(tau[r][j], -lim, lim);
    }
  t_command_ = t;
}

void Plant::set_applied_torques(const std::array<std::array<double, 6>, 2>& tau, double t) {
  set_joint_torques(tau, t);
  tau_start_ = tau_;
}

double Plant::applied_torque(int r, int j, double t) const {
  const double f = setup_.robots[r].torque_bandwidth_hz[j];
  if (!(f > 0)) return tau_[r][j];
  return tau_[r][j] + (tau_start_[r][j] - tau_[r][j]) * std::exp(-2 * M_PI * f * (t - t_command_));
}

double Plant::motor_angle(int robot, int joint, const double* y) const {
  return setup_.elastic_joints ? y[kMotors + robot * kRobotStates + joint] : y[robot * kRobotStates + joint];
}

double Plant::motor_velocity(int robot, int joint, const double* y) const {
  return setup_.elastic_joints ? y[kMotors + robot * kRobotStates + 6 + joint] : y[robot * kRobotStates + 6 + joint];
}

const RobotGeometry& Plant::geometry(int r, const double* y) const {
  const double* x = y + r * kRobotStates;
  RobotGeometry& g = geometry_[r];
  bool same = g.valid;
  for (int j = 0; j < 6; ++j) same = same && g.q[j] == x[j];
  if (same) return g;
  const PlantRobot& pr = setup_.robots[r];
  model::JointVector<double, 6> q{};
  for (int j = 0; j < 6; ++j) q[j] = g.q[j] = x[j];
  model::forward_kinematics(pr.chain, q, g.kinematics);
  g.pad = compose(pr.base_in_world, g.kinematics.tool);
  model::Jacobian<Q, 6> J{};
  model::jacobian(pr.chain, g.kinematics, J);
  for (int j = 0; j < 6; ++j)
    g.pad_linear[j] = pr.base_in_world.rotation * J.linear[j],
    g.pad_angular[j] = pr.base_in_world.rotation * J.angular[j];
  g.has_mass = false;
  g.valid = true;
  return g;
}

const RobotGeometry& Plant::dynamics_geometry(int r, const double* y) const {
  const RobotGeometry& g = geometry(r, y);
  if (g.has_mass) return g;
  RobotGeometry& m = geometry_[r];
  model::JointMatrix<double, 6> M{};
  model::mass_matrix(frictionless_[r], m.kinematics.local, M);
  // M is positive definite for any real chain; if rounding ever said otherwise, NaN accelerations
  // make the integrator reject the step rather than go on with a wrong one.
  m.has_mass = m.mass.factor(M);
  return m;
}

RobotMotion Plant::motion(int r, const double* y) const {
  RobotMotion m{&geometry(r, y), {}, {}};
  const double* qd = y + r * kRobotStates + 6;
  for (int j = 0; j < 6; ++j)
    m.pad_velocity += num::scale(qd[j], m.geometry->pad_linear[j]),
        m.pad_angular_velocity += num::scale(qd[j], m.geometry->pad_angular[j]);
  return m;
}

Pose Plant::pad_pose(int robot, const double* y) const {
  return geometry(robot, y).pad;
}

double Plant::lever_arm_m(int robot, int joint, const double* y) const {
  const Vec3& v = geometry(robot, y).pad_linear[joint];
  return std::sqrt(num::dot(v, v)) + setup_.contact.patch_radius_m;
}

Pose Plant::object_pose(const double* y) const {
  return {rotation_of_quaternion(y + kObject + 3), load3(y + kObject)};
}

ContactState Plant::contact(int i, const double* y) const {
  return contact_with(i, motion(i, y), y);
}

ContactState Plant::contact_with(int i, const RobotMotion& rm, const double* y) const {
  const ContactModel& cm = setup_.contact;
  const Pose obj = object_pose(y);
  const Vec3 v_o = load3(y + kObject + 7), w_o = load3(y + kObject + 10);
  const Pose face = compose(obj, setup_.object.faces[i]);
  const Vec3 n = face.rotation.col(0), t1 = face.rotation.col(1), t2 = face.rotation.col(2);
  ContactState c;
  c.point = rm.geometry->pad.origin;
  c.penetration_m = num::dot(face.origin - c.point, n);
  const Vec3 v_rel = rm.pad_velocity - (v_o + num::cross(w_o, c.point - obj.origin));
  const double rate = -num::dot(v_rel, n);
  const Vec3 lateral = (c.point - face.origin) - num::scale(-c.penetration_m, n);
  c.on_face = std::sqrt(num::dot(lateral, lateral)) < cm.face_half_width_m && c.penetration_m < cm.max_depth_m;
  c.normal_force_N = c.on_face && c.penetration_m > 0
                         ? std::max(0.0, cm.stiffness_N_m * c.penetration_m + cm.damping_N_s_m * rate)
                         : 0.0;

  // LuGre in the face's tangent axes and about the normal (arc at 2/3 of the patch radius).
  const double* z = y + kBristles + 3 * i;
  const double r_eff = 2.0 / 3.0 * cm.patch_radius_m;
  const double u[3] = {num::dot(v_rel, t1), num::dot(v_rel, t2), r_eff * num::dot(rm.pad_angular_velocity - w_o, n)};
  const double speed = std::hypot(u[0], u[1]);
  const bool touching = c.normal_force_N > 0;
  for (int k = 0; k < 3; ++k) {
    const double s = k < 2 ? speed : std::abs(u[2]);
    // Without contact the bristles relax within a millisecond (a new contact starts unloaded).
    c.bristle_rate[k] = touching ? cm.friction.bristle_rate(z[k], u[k], s) : -z[k] / 1e-3;
  }
  double f[3];
  for (int k = 0; k < 3; ++k) f[k] = cm.friction.force(c.normal_force_N, z[k], c.bristle_rate[k]);
  c.force_on_pad = num::scale(c.normal_force_N, n) + num::scale(f[0], t1) + num::scale(f[1], t2);
  c.moment_on_pad = num::scale(r_eff * f[2], n);
  c.tangential_force_N = std::hypot(f[0], f[1]);
  return c;
}

void Plant::pad_wrench(int i, const double* y, Vec3& force, Vec3& moment) const {
  const ContactState c = contact(i, y);
  const Pose pad = pad_pose(i, y);
  force = num::transpose_times(pad.rotation, c.force_on_pad);
  moment = num::transpose_times(pad.rotation, c.moment_on_pad);
}

void Plant::roots(const double* y, double* g) const {
  // Over the face: the penetration; elsewhere a negative constant (no contact can start there).
  for (int i = 0; i < 2; ++i) {
    const ContactState c = contact(i, y);
    g[i] = c.on_face ? c.penetration_m : -1.0;
  }
}

double Plant::energy(const double* y) const {
  double e = 0;
  for (int r = 0; r < 2; ++r) {
    const PlantRobot& pr = setup_.robots[r];
    const double* x = y + r * kRobotStates;
    const RobotGeometry& g = geometry(r, y);
    model::JointMatrix<double, 6> M{};
    model::mass_matrix(frictionless_[r], g.kinematics.local, M);
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) e += 0.5 * x[6 + i] * M[i][k] * x[6 + k];
    if (setup_.elastic_joints) {  // the rotors' motion and the gears' strain
      const double* m = y + kMotors + r * kRobotStates;
      for (int i = 0; i < 6; ++i)
        e += 0.5 * pr.chain.drives[i].rotor_inertia * m[6 + i] * m[6 + i] +
             0.5 * pr.gear_stiffness_N_m_per_rad[i] * (m[i] - x[i]) * (m[i] - x[i]);
    }
    for (int i = 0; i < 6; ++i) {
      const Pose& f = g.kinematics.frame[i];
      const Vec3 com =
          pr.base_in_world.origin + pr.base_in_world.rotation * (f.origin + f.rotation * pr.chain.bodies[i].com);
      e -= pr.chain.bodies[i].mass * num::dot(setup_.gravity, com);
    }
  }
  const Pose obj = object_pose(y);
  const Vec3 v = load3(y + kObject + 7), w = load3(y + kObject + 10);
  const Mat3 Th =
      num::mul<double>(num::mul<double>(obj.rotation, setup_.object.inertia_kg_m2), num::transpose(obj.rotation));
  e += 0.5 * setup_.object.mass_kg * num::dot(v, v) + 0.5 * num::dot(w, Th * w) -
       setup_.object.mass_kg * num::dot(setup_.gravity, obj.origin);
  return e;
}

}  // namespace cograsp::sim
