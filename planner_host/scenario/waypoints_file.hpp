// A joint path from a CSV file (path.waypoints_file), as a sampling-based planner or MoveIt writes
// one: a header naming the URDF's joints in any order, each with its unit ("joint_1 [rad]" or
// "joint_1 [deg]"), then one joint vector per row. Errors name the file, line and column.
#pragma once

#include <string>
#include <vector>

#include "planner_host/robot/robot_description.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario {

struct WaypointRows {
  std::vector<JointValues> q_rad;  // in the robot's joint order
  std::vector<int> line;           // of each row in the file
};

// Throws io::InputError.
WaypointRows read_waypoints_file(const std::string& file, const robot::RobotDescription& robot);

}  // namespace cograsp::scenario
