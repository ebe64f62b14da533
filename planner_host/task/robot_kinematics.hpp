// One robot of the scenario placed in the world, with its contact-frame tool: forward kinematics,
// the world-frame Jacobian, inverse kinematics by Newton's method, and q', q'', q''' along a tool
// path by Taylor expansion of the generic kinematics (the model instantiated with math::Jet).
#pragma once

#include <Eigen/Dense>

#include "firmware/model/jacobian.hpp"
#include "planner_host/path/object_path.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::task {

using Q = model::DoubleQuantities;
using Chain6 = model::Chain<Q, 6>;
using Vec6d = std::array<double, 6>;
using Mat66 = Eigen::Matrix<double, 6, 6>;

// q(s) and its derivatives with respect to the path parameter s.
struct JointPathPoint {
  Vec6d q{}, dq{}, ddq{}, dddq{};
};

// The tool (contact frame) in the robot's base frame along a joint motion, with time derivatives:
// position and its first three, rotation and its first, angular velocity and its first two.
struct ToolMotion {
  std::array<num::Vec3<double>, 4> position{};          // r, v, a, jerk
  std::array<num::Mat3<double>, 2> rotation{};          // R, R'
  std::array<num::Vec3<double>, 3> angular_velocity{};  // ω, ω', ω''
};

struct IkResult {
  Vec6d q{};
  double residual = 0;  // max of |position error| [m] and |rotation error| [rad]
  int iterations = 0;
  bool converged = false;
};

class RobotKinematics {
 public:
  explicit RobotKinematics(const scenario::RobotSetup& setup);

  const Chain6& chain() const { return chain_; }  // rigid bodies + drives, tool = contact frame
  const scenario::RobotSetup& setup() const { return *setup_; }
  Vec6d initial_q() const;  // the scenario's initial_q_rad
  scenario::Pose tool_in_world(const Vec6d& q) const;
  Mat66 jacobian_world(const Vec6d& q) const;  // rows vx vy vz wx wy wz, at the contact origin
  double condition_number(const Vec6d& q) const;

  // The tool's motion in the base frame for joint values and their first three time derivatives.
  ToolMotion tool_motion(const Vec6d& q, const Vec6d& dq, const Vec6d& ddq, const Vec6d& dddq) const;

  // Newton's method from q_start to the tool pose `target` (world), residual <= tolerance.
  IkResult solve(const scenario::Pose& target, const Vec6d& q_start, double tolerance = 1e-10,
                 int max_iterations = 100) const;

  // q', q'', q''' at q0 for the tool path `target(s0 + e)` (world), order by order: at order k the
  // tool pose's k-th Taylor coefficient is linear in q_k through J(q0).
  template <int N>
  JointPathPoint derivatives(const path::PoseExpansion<N>& target, const Vec6d& q0) const;

 private:
  const scenario::RobotSetup* setup_;
  Chain6 chain_;
};

}  // namespace cograsp::task
