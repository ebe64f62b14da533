// A robot's joint limits and where each comes from: the scenario (limits.velocity_rad_s, ...), a
// MoveIt joint_limits.yaml (limits.joint_limits_yaml: has_velocity_limits / max_velocity,
// has_acceleration_limits / max_acceleration, has_jerk_limits / max_jerk per joint), or the URDF
// (<limit velocity>, and effort with torque_N_m: urdf). A limit found nowhere is an error naming
// the joint and the limit. `cograsp check` prints the sources.
#pragma once

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario {

// Reads n["limits"] into r.limits (r.robot loaded); `torque_required` false lets the torque be
// unlimited when the scenario gives none. Throws io::InputError.
void read_joint_limits(const io::YamlNode& n, const std::string& scenario_file, RobotSetup& r, bool torque_required);

}  // namespace cograsp::scenario
