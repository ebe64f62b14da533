// `cograsp check` for a joint-space scenario: what its path asks of the robot, for a person to read
// before planning. The path is sampled finely: a quintic spline may leave a joint's range between
// waypoints that lie inside it, and that is a failed check.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner_host/scenario/joint_scenario.hpp"

namespace cograsp::planner {

// Waypoints and interpolation, the joint-space length, each joint's range used (and where it leaves
// its limits, if it does), the largest condition number of J and the smallest manipulability.
// "ok" is false when a joint leaves its range.
nlohmann::json joint_check_report(const scenario::JointScenario& scenario);
std::string format_joint_check_report(const nlohmann::json& report);
// One line per joint that the path takes out of its range ("joint_2 goes -1.784 .. 0.666 rad,
// beyond its limits -1.657 .. 2.355, first at s = 0.431"); none when every joint stays inside.
std::vector<std::string> joint_range_warnings(const nlohmann::json& report);

}  // namespace cograsp::planner
