// The planning problem of a joint-space path of one robot of 1 to 7 joints: q(s) through the
// waypoints (a straight line or a C⁴ quintic spline), velocity, acceleration and jerk limits,
// optionally torques with the robot's dynamics and the power.
#pragma once

#include <optional>

#include "planner_host/planner/joint_motion.hpp"
#include "planner_host/planner/path_fit.hpp"
#include "planner_host/planner/problem.hpp"
#include "planner_host/scenario/joint_scenario.hpp"

namespace cograsp::planner {

class JointPath {
 public:
  explicit JointPath(const scenario::JointScenario& s);
  JointMotion at(double s) const;
  int joints() const { return joints_; }
  std::size_t knots_used() const { return knots_used_; }   // waypoints the spline passes through
  double deviation_rad() const { return deviation_rad_; }  // of a fitted path from its waypoints

 private:
  std::vector<scenario::JointValues> waypoints_;
  int joints_ = 0;
  std::size_t knots_used_ = 2;
  double deviation_rad_ = 0;
  std::optional<JointSpline> spline_;  // none: the straight line between two waypoints
};

// The robot as the joint-space constraints take it: its chain with the drives, the same without
// friction (the inertial part of (34)), and gravity in its base frame.
struct JointModel {
  explicit JointModel(const scenario::JointScenario& s);
  robot::AnyChain chain, inertial;
  num::Vec3<double> gravity_in_base;
};

// The coefficients at s (torques only when the scenario limits them).
Sample joint_sample(const JointModel& model, const JointMotion& q);
Problem build_joint_problem(const scenario::JointScenario& s, const JointPath& path, int N_s, int N_ch);

}  // namespace cograsp::planner
