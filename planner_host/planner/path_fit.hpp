// A dense joint path (a sampling-based planner's, MoveIt's: thousands of waypoints, rounded) is
// not interpolated point by point: a quintic spline through every one of them follows their
// rounding and its third derivative with it. Instead the fewest waypoints are kept as knots whose
// spline passes within a stated tolerance of every waypoint: knots are added in the middle of each
// interval that deviates, until none does.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "planner_host/path/quintic_spline.hpp"
#include "planner_host/planner/joint_motion.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::planner {

// A C4 path through waypoints over their chord length: quintic splines in R^3, one per three
// joints (joints 1-3, 4-6, 7), the last one's unused coordinates zero.
struct JointSpline {
  int joints = 0;
  std::vector<double> knots;  // normalized chord length of the waypoints kept
  std::vector<std::unique_ptr<path::QuinticSpline>> groups;
  scenario::JointValues at(double s) const;
  JointMotion motion(double s) const;  // q and its first three derivatives
};
JointSpline spline_through(const std::vector<scenario::JointValues>& waypoints);

struct PathFit {
  std::vector<std::size_t> kept;  // indices of the waypoints that are knots
  double deviation_rad = 0;       // the largest |q_spline - q_waypoint| over joints and waypoints
};

// tolerance_rad > 0. The deviation of waypoint i is taken at its own chord-length position between
// the knots around it (at most the distance to the path, never less).
PathFit fit_path(const std::vector<scenario::JointValues>& waypoints, double tolerance_rad);

}  // namespace cograsp::planner
