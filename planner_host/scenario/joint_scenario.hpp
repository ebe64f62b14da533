// A joint-space scenario: one robot, a path in joint space and its limits, no object. For users who
// need jerk-limited time-optimal path following of a single robot (schema: docs/scenario.md).
#pragma once

#include <string>
#include <vector>

#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario {

struct JointScenario {
  std::string file;
  std::string name;
  Vec3 gravity_m_s2{0, 0, -9.81};
  RobotSetup robot;
  std::string interpolation = "linear";    // linear (two waypoints) | quintic_spline
  std::vector<JointValues> waypoints_rad;  // one value per joint each
  double fit_tolerance_rad = 0;            // > 0: a fitted spline within it (dense paths), else through every waypoint
  bool has_power = false;
  double power_min_W = 0, power_max_W = 0;
  PlannerSettings planner;
};

// The `mode` key of a scenario file: cooperative_grasp (default) or joint_space.
std::string scenario_mode(const std::string& file);
std::string scenario_mode(const io::YamlNode& root);
JointScenario load_joint_scenario(const std::string& file);
JointScenario load_joint_scenario(const io::YamlNode& root);  // as load_scenario(root)

}  // namespace cograsp::scenario
