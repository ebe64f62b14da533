// The plant's equations of motion, split f = f_E + f_I for an implicit–explicit method (plant.hpp).
#include <array>
#include <cmath>

#include "firmware/model/rnea.hpp"
#include "firmware/num/lu_solve.hpp"
#include "firmware/num/scalar_double.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {
namespace {

Vec3 load3(const double* y) {
  return {y[0], y[1], y[2]};
}

// Θ⁻¹ b for the object's inertia Θ in the world frame.
Vec3 solve_inertia(const Mat3& Theta, const Vec3& b) {
  num::Matrix<double, 3, 3> A{};
  num::Matrix<double, 3, 1> x{};
  for (int i = 0; i < 3; ++i) {
    x(i, 0) = b[i];
    for (int k = 0; k < 3; ++k) A(i, k) = Theta.m[i][k];
  }
  num::lu_solve(A, x);
  return {x(0, 0), x(1, 0), x(2, 0)};
}

// b ← M⁻¹ b, or NaN if M could not be factorised (the integrator then rejects the step).
void mass_solve(const RobotGeometry& g, double* b) {
  if (g.has_mass) return g.mass.solve(b);
  for (int j = 0; j < 6; ++j) b[j] = std::nan("");
}

}  // namespace

// f_E of robot r: the free chain under the applied torques and gravity, q'' = M⁻¹ (τ − c − g − viscous)
// with rigid joints; with elastic joints q'' = −M⁻¹ (c + g) and the rotor's θ'' = (τ − viscous θ') / B.
void Plant::free_robot_accelerations(int r, double t, const double* y, double* ydot) const {
  const PlantRobot& pr = setup_.robots[r];
  const RobotGeometry& g = dynamics_geometry(r, y);
  const double* x = y + r * kRobotStates;
  double* dx = ydot + r * kRobotStates;
  model::RneaInput<Q, 6> in{};
  for (int j = 0; j < 6; ++j) in.q[j] = x[j], in.qd[j] = x[6 + j];
  in.gravity = num::transpose_times(pr.base_in_world.rotation, setup_.gravity);
  model::JointVector<double, 6> bias{};
  model::rnea(frictionless_[r], g.kinematics.local, in, bias);
  double b[6];
  for (int i = 0; i < 6; ++i) {
    const double tau = applied_torque(r, i, t);
    if (setup_.elastic_joints) {
      const auto& d = pr.chain.drives[i];
      const double* m = y + kMotors + r * kRobotStates;
      double* dm = ydot + kMotors + r * kRobotStates;
      dm[i] = m[6 + i];
      dm[6 + i] = (tau - d.viscous * m[6 + i]) / d.rotor_inertia;
      b[i] = -bias[i];
    } else {
      b[i] = tau - bias[i];
    }
  }
  mass_solve(g, b);
  for (int j = 0; j < 6; ++j) dx[j] = x[6 + j], dx[6 + j] = b[j];
}

// f_I of robot r: the pad's wrench through Jᵀ, the drives' Coulomb friction (smoothed, where the rotor
// turns) and, with elastic joints, the gears' torque τ_s = K (θ − q) + D (θ' − q') on link and rotor.
void Plant::coupled_robot_accelerations(int r, const double* y, const ContactState& c, double* ydot) const {
  const PlantRobot& pr = setup_.robots[r];
  const RobotGeometry& g = dynamics_geometry(r, y);
  const double* x = y + r * kRobotStates;
  double* dx = ydot + r * kRobotStates;
  double b[6];
  for (int j = 0; j < 6; ++j)
    b[j] = num::dot(g.pad_linear[j], c.force_on_pad) + num::dot(g.pad_angular[j], c.moment_on_pad);
  for (int i = 0; i < 6; ++i) {
    const auto& d = pr.chain.drives[i];
    const double turn = motor_velocity(r, i, y);
    const double coulomb =
        (turn >= 0 ? d.coulomb_positive : -d.coulomb_negative) * std::tanh(turn / pr.coulomb_velocity_scale);
    if (setup_.elastic_joints) {
      const double* m = y + kMotors + r * kRobotStates;
      const double tau_s =
          pr.gear_stiffness_N_m_per_rad[i] * (m[i] - x[i]) + pr.gear_damping_N_m_s_per_rad[i] * (m[6 + i] - x[6 + i]);
      ydot[kMotors + r * kRobotStates + 6 + i] = (-tau_s - coulomb) / d.rotor_inertia;
      b[i] += tau_s;
    } else {
      b[i] -= coulomb;
    }
  }
  mass_solve(g, b);
  for (int j = 0; j < 6; ++j) dx[6 + j] = b[j];
}

// The object, Newton–Euler in the world frame with q' = ½ (0, ω) ⊗ q. Without contacts (c null) the
// free body of f_E: its kinematics, gravity, the gyroscopic term; with them the pads' wrenches (f_I).
void Plant::object_accelerations(const double* y, const ContactState* c, double* ydot) const {
  const double* o = y + kObject;
  double* d = ydot + kObject;
  if (supported_) return;
  const Pose obj = object_pose(y);
  const Vec3 v = load3(o + 7), w = load3(o + 10);
  const Mat3 Theta =
      num::mul<double>(num::mul<double>(obj.rotation, setup_.object.inertia_kg_m2), num::transpose(obj.rotation));
  if (c) {
    Vec3 F{}, T{};
    for (int i = 0; i < 2; ++i) {
      F -= c[i].force_on_pad;
      T -= num::cross(c[i].point - obj.origin, c[i].force_on_pad) + c[i].moment_on_pad;
    }
    const Vec3 dw = solve_inertia(Theta, T);
    for (int k = 0; k < 3; ++k) d[7 + k] = F[k] / setup_.object.mass_kg, d[10 + k] = dw[k];
    return;
  }
  const Vec3 dw = solve_inertia(Theta, -num::cross(w, Theta * w));
  for (int k = 0; k < 3; ++k) d[k] = v[k], d[7 + k] = setup_.gravity[k], d[10 + k] = dw[k];
  const double qw = o[3], qx = o[4], qy = o[5], qz = o[6];
  d[3] = 0.5 * (-w.x * qx - w.y * qy - w.z * qz);
  d[4] = 0.5 * (w.x * qw + w.y * qz - w.z * qy);
  d[5] = 0.5 * (-w.x * qz + w.y * qw + w.z * qx);
  d[6] = 0.5 * (w.x * qy - w.y * qx + w.z * qw);
}

void Plant::explicit_derivatives(double t, const double* y, double* ydot) const {
  for (int k = 0; k < state_count(); ++k) ydot[k] = 0;
  for (int r = 0; r < 2; ++r) free_robot_accelerations(r, t, y, ydot);
  object_accelerations(y, nullptr, ydot);
}

void Plant::implicit_derivatives(const double* y, double* ydot) const {
  for (int k = 0; k < state_count(); ++k) ydot[k] = 0;
  const RobotMotion rm[2] = {motion(0, y), motion(1, y)};
  const ContactState c[2] = {contact_with(0, rm[0], y), contact_with(1, rm[1], y)};
  for (int r = 0; r < 2; ++r) coupled_robot_accelerations(r, y, c[r], ydot);
  object_accelerations(y, c, ydot);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) ydot[kBristles + 3 * i + k] = c[i].bristle_rate[k];
}

bool Plant::is_position_row(int i) const {
  const auto robot_position = [](int k) { return k >= 0 && k < 2 * kRobotStates && k % kRobotStates < 6; };
  if (i >= kObject && i < kObject + 7) return true;
  return robot_position(i) || (setup_.elastic_joints && robot_position(i - kMotors));
}

void Plant::derivatives(double t, const double* y, double* ydot) const {
  std::array<double, kElasticStates> coupled{};
  explicit_derivatives(t, y, ydot);
  implicit_derivatives(y, coupled.data());
  for (int k = 0; k < state_count(); ++k) ydot[k] += coupled[k];
}

}  // namespace cograsp::sim
