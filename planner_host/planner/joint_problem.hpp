// The planning problem of a joint-space path of one robot: q(s) through the waypoints (a straight
// line or a C⁴ quintic spline), velocity, acceleration and jerk limits, optionally torques with
// the robot's dynamics and the power.
#pragma once

#include <memory>

#include "planner_host/path/quintic_spline.hpp"
#include "planner_host/planner/problem.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/task/robot_kinematics.hpp"

namespace cograsp::planner {

class JointPath {
 public:
  explicit JointPath(const scenario::JointScenario& s);
  task::JointPathPoint at(double s) const;
  std::size_t knots_used() const { return knots_used_; }   // waypoints the spline passes through
  double deviation_rad() const { return deviation_rad_; }  // of a fitted path from its waypoints

 private:
  std::vector<scenario::Vec6> waypoints_;
  bool linear_ = true;
  std::size_t knots_used_ = 2;
  double deviation_rad_ = 0;
  std::unique_ptr<path::QuinticSpline> first_, second_;  // joints 1-3 and 4-6
};

// The coefficients at s (torques only when the scenario limits them).
Sample joint_sample(const scenario::JointScenario& s, const task::Chain6& chain, const task::JointPathPoint& q);
Problem build_joint_problem(const scenario::JointScenario& s, const JointPath& path, int N_s, int N_ch);

}  // namespace cograsp::planner
