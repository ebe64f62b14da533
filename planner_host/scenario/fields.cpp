#include "planner_host/scenario/fields.hpp"

#include <cmath>
#include <filesystem>

#include "planner_host/math/so3.hpp"
#include "planner_host/robot/load_urdf.hpp"
#include "planner_host/scenario/joint_limits.hpp"

namespace cograsp::scenario::fields {

using io::YamlNode;
constexpr double kDeg = M_PI / 180.0;

Vec3 read_vec3(const YamlNode& n) {
  const auto v = n.as_doubles(3);
  return {v[0], v[1], v[2]};
}

// One of `rad_key` or `deg_key` (the latter converted), exactly one present.
const char* pick(const YamlNode& parent, const char* rad_key, const char* deg_key) {
  const bool r = parent.has(rad_key), d = parent.has(deg_key);
  if (r == d) throw parent.error(std::string("give exactly one of ") + rad_key + " or " + deg_key);
  return r ? rad_key : deg_key;
}

Mat3 read_rotation(const YamlNode& parent) {
  if (parent.has("quaternion_xyzw") && (parent.has("rpy_rad") || parent.has("rpy_deg")))
    throw parent.error("give one rotation: quaternion_xyzw or rpy_rad or rpy_deg, not two");
  if (parent.has("quaternion_xyzw")) {
    const YamlNode qn = parent["quaternion_xyzw"];
    auto q = qn.as_doubles(4);
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(n - 1) < 1e-6)) throw qn.error("a unit quaternion is expected (norm " + std::to_string(n) + ")");
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
  }
  if (!parent.has("rpy_rad") && !parent.has("rpy_deg")) return math::identity();
  const char* key = pick(parent, "rpy_rad", "rpy_deg");
  Vec3 rpy = read_vec3(parent[key]);
  if (key == std::string("rpy_deg")) rpy = num::scale(kDeg, rpy);
  return math::rotation_from_rpy(rpy.x, rpy.y, rpy.z);
}

Pose read_pose(const YamlNode& n) {
  n.expect_keys({"xyz_m", "rpy_rad", "rpy_deg", "quaternion_xyzw"});
  return {read_rotation(n), n.has("xyz_m") ? read_vec3(n["xyz_m"]) : Vec3::zero()};
}

Vec6 read_vec6(const YamlNode& n) {
  const auto v = n.as_doubles(6);
  Vec6 r{};
  for (int i = 0; i < 6; ++i) r[i] = v[i];
  return r;
}

JointValues read_joint_values(const YamlNode& n, int joints) {
  if (!n.raw().IsSequence() || n.size() != static_cast<std::size_t>(joints))
    throw n.error("expected a list of " + std::to_string(joints) + " numbers, one per joint of the chain");
  return n.as_doubles(static_cast<std::size_t>(joints));
}

JointValues read_positive_joint_values(const YamlNode& parent, const char* rad_key, const char* deg_key, int joints) {
  const char* key = pick(parent, rad_key, deg_key);
  const YamlNode n = parent[key];
  JointValues v = read_joint_values(n, joints);
  for (int i = 0; i < joints; ++i) {
    if (!(v[i] > 0)) throw n.at(i).error("must be > 0");
    if (key == std::string(deg_key)) v[i] *= kDeg;
  }
  return v;
}

double positive(const YamlNode& n) {
  const double v = n.as_double();
  if (!(v > 0)) throw n.error("must be > 0, got " + n.as_string());
  return v;
}

int positive_int(const YamlNode& n, int min, int max) {
  const int v = n.as_int();
  if (v < min || v > max)
    throw n.error("must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
  return v;
}

std::string path_beside(const YamlNode& n, const std::string& scenario_file) {
  const std::filesystem::path p(n.as_string());
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(scenario_file).parent_path() / p).lexically_normal().string();
}

RobotSetup read_robot(const YamlNode& n, const std::string& file, bool torque_required) {
  // Joint-space scenarios (torque optional) need neither a tool nor an initial configuration.
  const bool grasping = torque_required;
  n.expect_keys({"name", "urdf", "drives", "base_link", "tip_link", "base_pose", "tool_pose", "initial_q_rad",
                 "initial_q_deg", "limits"});
  RobotSetup r;
  r.name = n["name"].as_string();
  const std::string urdf = path_beside(n["urdf"], file);
  // Without a drive file (joint space only) the joints are rigid bodies with the URDF's <dynamics>.
  const std::string drives = grasping || n.has("drives") ? path_beside(n["drives"], file) : "";
  r.robot = robot::load_urdf(urdf, n["base_link"].as_string(), n["tip_link"].as_string());
  const int joints = r.joints();
  if (grasping && joints != 6)  // the task model's inverse kinematics takes a square Jacobian
    throw n["tip_link"].error("the chain has " + std::to_string(joints) +
                              " joints; a cooperative grasp needs 6 (other joint counts: mode joint_space)");
  if (joints < 1 || joints > kMaxArmJoints)
    throw n["tip_link"].error("the chain has " + std::to_string(joints) + " joints; 1 to " +
                              std::to_string(kMaxArmJoints) + " are supported");
  if (!drives.empty()) robot::load_drive_file(drives, r.robot);  // its joints named as the chain's
  r.base_in_world = grasping || n.has("base_pose") ? read_pose(n["base_pose"]) : Pose{math::identity(), Vec3::zero()};
  r.tool_in_flange = grasping || n.has("tool_pose") ? read_pose(n["tool_pose"]) : Pose{math::identity(), Vec3::zero()};
  if (!grasping && !n.has("initial_q_rad") && !n.has("initial_q_deg")) {
    read_joint_limits(n, file, r, torque_required);
    return r;
  }
  const char* qkey = pick(n, "initial_q_rad", "initial_q_deg");
  const YamlNode qn = n[qkey];
  r.initial_q_rad = read_joint_values(qn, joints);
  for (int j = 0; j < joints; ++j) {
    if (qkey == std::string("initial_q_deg")) r.initial_q_rad[j] *= kDeg;
    const auto& l = r.robot.joints[j].limits;
    if (r.initial_q_rad[j] < l.lower_rad || r.initial_q_rad[j] > l.upper_rad)
      throw qn.at(j).error("outside the joint range of " + r.robot.joints[j].name + " [" + std::to_string(l.lower_rad) +
                           ", " + std::to_string(l.upper_rad) + "] rad");
  }
  read_joint_limits(n, file, r, torque_required);
  return r;
}

void read_planner(const YamlNode& root, PlannerSettings& s) {
  if (!root.has("planner")) return;
  const YamlNode p = root["planner"];
  p.expect_keys({"N_s", "N_z", "N_ch", "period_s", "condition_limit"});
  if (p.has("N_s")) s.N_s = positive_int(p["N_s"], kGrid.N_s_min, kGrid.N_s_max);
  if (p.has("N_z")) s.N_z = positive_int(p["N_z"], kGrid.N_z_min, kGrid.N_z_max);
  if (p.has("N_ch")) s.N_ch = positive_int(p["N_ch"], kGrid.N_ch_min, kGrid.N_ch_max);
  if (p.has("period_s")) {
    s.period_s = positive(p["period_s"]);
    if (!(s.period_s >= kGrid.period_min_s && s.period_s <= kGrid.period_max_s))
      throw p["period_s"].error("must be from 1e-5 s to 1 s (the controller's cycle)");
  }
  if (p.has("condition_limit")) s.condition_limit = positive(p["condition_limit"]);
}

}  // namespace cograsp::scenario::fields
