// The coefficients of constraints (31)–(37) at one point s of the path, for both robots (section V):
// with z = ṡ², every constrained quantity is a known function of (z, z', z'') whose coefficients
// depend on s only.
#pragma once

#include <array>

#include "planner_host/task/grasp.hpp"
#include "planner_host/task/robot_kinematics.hpp"

namespace cograsp::task {

// f = a z' + b z + c for one scalar force component.
struct ForceCoefficients {
  double a = 0, b = 0, c = 0;
  double at(double z, double dz) const { return a * dz + b * z + c; }
};

struct RobotCoefficients {
  JointPathPoint joint;  // q, q', q'', q''': velocity (31), acceleration (32) and jerk (33) terms
  // Joint torques (3) with the object's share (23)–(24): Q = a z' + b z + c + d √z.
  Vec6d a{}, b{}, c{}, d{};
  // The wrench end effector i exerts on the object (world): h_E = hA z' + hB z + hC (19)–(22).
  Vec6 hA, hB, hC;
  // Normal (pressing: positive) and tangential components in the contact frame (25).
  ForceCoefficients normal, tangential1, tangential2;
  // Friction cone (29): a_μ z'² + (b_μ1 + b_μ2) z' + c_μ1 z² + c_μ2 z + c_μ3 <= 0, b_μ1 multiplying z z'.
  double a_mu = 0, b_mu1 = 0, b_mu2 = 0, c_mu1 = 0, c_mu2 = 0, c_mu3 = 0;
};

struct PathPoint {
  double s = 0;
  path::ObjectKinematics object;
  std::array<RobotCoefficients, 2> robots;
  // Power of both robots together (35): P = (power_a z' + power_b z + power_c) √z + power_d z.
  double power_a = 0, power_b = 0, power_c = 0, power_d = 0;

  Vec6d torque(int r, double z, double dz) const;          // (3)
  double power(double z, double dz) const;                 // (35)
  double friction_cone(int r, double z, double dz) const;  // (29): <= 0 inside the cone
};

// The friction cone (29) of one contact from its normal and tangential coefficients (eq. 29 with μ²,
// NOTES.md). The b_μ1 term multiplies z z' (the extracted formula prints it as a z' coefficient).
void friction_cone_coefficients(RobotCoefficients& r, double mu);

}  // namespace cograsp::task
