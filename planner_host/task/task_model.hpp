// The task model: everything from the scenario up to the coefficients of (31)–(37) along the path.
// The object's path, both robots' inverse kinematics along it (Newton from the previous solution,
// starting from the scenario's initial configurations), singularity and joint-limit checks, and
// the constraint coefficients at any s.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "planner_host/task/coefficients.hpp"

namespace cograsp::task {

// Both robots' joint positions at one s, for continuing the inverse kinematics from there.
using Configuration = std::array<Vec6d, 2>;

class TaskModel {
 public:
  // Walks the path on a fine grid from the initial configurations; throws io::InputError naming
  // the robot, the joint and the s where a waypoint is out of reach, a configuration is singular
  // (condition number above planner.condition_limit) or a joint leaves its range.
  explicit TaskModel(const scenario::Scenario& scenario);

  const scenario::Scenario& scenario() const { return *scenario_; }
  const path::ObjectPath& object_path() const { return *path_; }
  const RobotKinematics& robot(int r) const { return *robots_[r]; }

  // Both robots' configurations at s, by Newton's method from the nearest walked point.
  Configuration configuration(double s) const;
  // The coefficients at s (configuration(s) when `near` is not given).
  PathPoint at(double s) const;
  PathPoint at(double s, const Configuration& near) const;
  // N points evenly spaced in s, s_0 = 0, s_{N-1} = 1.
  std::vector<PathPoint> grid(int n) const;

  // The desired tool (contact) pose of robot r at s: the object's pose, the grasp, and the virtual
  // penetration Δx into the object along the contact normal (section V.B).
  path::PoseExpansion<path::ObjectPath::kOrder> tool_target(int r, double s) const;

  // The walked points (s, configuration), for reports.
  const std::vector<std::pair<double, Configuration>>& walk() const { return walk_; }

 private:
  const scenario::Scenario* scenario_;
  std::unique_ptr<path::ObjectPath> path_;
  std::array<std::unique_ptr<RobotKinematics>, 2> robots_;
  std::array<Chain6, 2> inertial_;  // rotor inertia, no friction: the a, b coefficients
  std::vector<std::pair<double, Configuration>> walk_;
};

}  // namespace cograsp::task
