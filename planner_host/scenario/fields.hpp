// Reading the fields that scenario files share (poses, joint vectors with rad/deg variants, robots).
#pragma once

#include <string>

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario::fields {

Vec3 read_vec3(const io::YamlNode& n);
// One of `rad_key` or `deg_key` present in `parent` (exactly one): which.
const char* pick(const io::YamlNode& parent, const char* rad_key, const char* deg_key);
Mat3 read_rotation(const io::YamlNode& parent);  // rpy_rad | rpy_deg | quaternion_xyzw (identity if none)
Pose read_pose(const io::YamlNode& n);
Vec6 read_vec6(const io::YamlNode& n);
JointValues read_joint_values(const io::YamlNode& n, int joints);  // one per joint
// One of rad_key or deg_key (deg converted), every value > 0.
JointValues read_positive_joint_values(const io::YamlNode& parent, const char* rad_key, const char* deg_key,
                                       int joints);
double positive(const io::YamlNode& n);
int positive_int(const io::YamlNode& n, int min, int max = 1 << 30);
std::string path_beside(const io::YamlNode& n, const std::string& scenario_file);
// A robot entry; `torque_required` false lets limits.torque_N_m be absent (no torque constraint).
RobotSetup read_robot(const io::YamlNode& n, const std::string& file, bool torque_required = true);
void read_planner(const io::YamlNode& root, PlannerSettings& p);

}  // namespace cograsp::scenario::fields
