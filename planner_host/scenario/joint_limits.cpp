#include "planner_host/scenario/joint_limits.hpp"

#include <cmath>
#include <map>
#include <optional>

#include "planner_host/scenario/fields.hpp"

namespace cograsp::scenario {
namespace {

using io::YamlNode;

constexpr const char* kKind[] = {"velocity", "acceleration", "jerk"};

// One joint's entry of a MoveIt joint_limits.yaml: for each kind its limit and the line, if it has one.
struct MoveItJoint {
  std::optional<double> limit[3];
  int line[3] = {};
};

// A MoveIt joint_limits.yaml: joint_limits.<joint>.has_<kind>_limits and max_<kind>.
std::map<std::string, MoveItJoint> read_moveit_limits(const std::string& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_keys({"joint_limits", "default_velocity_scaling_factor", "default_acceleration_scaling_factor"});
  std::map<std::string, MoveItJoint> out;
  const YamlNode joints = root["joint_limits"];
  for (const std::string& name : joints.keys()) {
    const YamlNode j = joints[name];
    j.expect_keys({"has_position_limits", "min_position", "max_position", "has_velocity_limits", "max_velocity",
                   "has_acceleration_limits", "max_acceleration", "has_jerk_limits", "max_jerk", "has_effort_limits",
                   "max_effort", "angle_wraps"});
    MoveItJoint m;
    for (int k = 0; k < 3; ++k) {
      const std::string has = std::string("has_") + kKind[k] + "_limits", max = std::string("max_") + kKind[k];
      if (!j.has(has) || !j[has].as_bool()) continue;
      m.limit[k] = fields::positive(j[max]);  // a limit it says it has must be there, and > 0
      m.line[k] = j[max].line();
    }
    out[name] = m;
  }
  return out;
}

// Velocity, acceleration or jerk of every joint: the scenario's values (one per joint), else joint_limits.yaml,
// else (velocity) the URDF.
void read_kind(const YamlNode& lim, int kind, const char* rad, const char* deg, const std::string& yaml_file,
               const std::map<std::string, MoveItJoint>& moveit, RobotSetup& r) {
  JointValues& v =
      kind == 0 ? r.limits.velocity_rad_s : (kind == 1 ? r.limits.acceleration_rad_s2 : r.limits.jerk_rad_s3);
  const int joints = r.joints();
  if (lim.has(rad) || lim.has(deg)) {
    v = fields::read_positive_joint_values(lim, rad, deg, joints);
    r.limits.source[kind].assign(joints, "scenario");
    return;
  }
  v.assign(joints, 0.0);
  r.limits.source[kind].assign(joints, "");
  for (int j = 0; j < joints; ++j) {
    const robot::JointDescription& jd = r.robot.joints[j];
    const auto m = moveit.find(jd.name);
    if (m != moveit.end() && m->second.limit[kind]) {
      v[j] = *m->second.limit[kind];
      r.limits.source[kind][j] = yaml_file + ":" + std::to_string(m->second.line[kind]);
    } else if (kind == 0 && jd.limits.velocity_rad_s > 0 && std::isfinite(jd.limits.velocity_rad_s)) {
      v[j] = jd.limits.velocity_rad_s;
      r.limits.source[kind][j] = "URDF " + r.robot.urdf_file;
    } else {
      std::string m_text = std::string("no ") + kKind[kind] + " limit for " + jd.name + ": give limits." + rad;
      if (!yaml_file.empty())
        m_text.append(", or has_")
            .append(kKind[kind])
            .append("_limits and max_")
            .append(kKind[kind])
            .append(" for it in ")
            .append(yaml_file);
      if (kind == 0) m_text.append(", or velocity in its URDF <limit>");
      throw lim.error(m_text);
    }
  }
}

void read_torque(const YamlNode& lim, RobotSetup& r, bool torque_required) {
  const int joints = r.joints();
  r.limits.has_torque = torque_required || lim.has("torque_N_m");
  r.limits.torque_N_m.assign(joints, 0.0);
  if (!r.limits.has_torque) {
    r.limits.source[3].assign(joints, "none");
    return;
  }
  const YamlNode tn = lim["torque_N_m"];
  if (tn.raw().IsScalar() && tn.as_string() == "urdf") {  // each joint's <limit effort>
    for (int j = 0; j < joints; ++j) {
      const robot::JointDescription& jd = r.robot.joints[j];
      if (!(jd.limits.effort_N_m > 0 && std::isfinite(jd.limits.effort_N_m)))
        throw tn.error("no effort limit for " + jd.name + " in " + r.robot.urdf_file);
      r.limits.torque_N_m[j] = jd.limits.effort_N_m;
    }
    r.limits.source[3].assign(joints, "URDF " + r.robot.urdf_file);
    return;
  }
  r.limits.torque_N_m = fields::read_joint_values(tn, joints);
  for (int j = 0; j < joints; ++j)
    if (!(r.limits.torque_N_m[j] > 0)) throw tn.at(j).error("must be > 0");
  r.limits.source[3].assign(joints, "scenario");
}

void read_torque_speed(const YamlNode& lim, RobotSetup& r) {
  if (!lim.has("torque_speed")) return;
  const YamlNode ts = lim["torque_speed"];
  const std::string mode = ts.as_string();
  if (mode != "drives" && mode != "constant") throw ts.error("expected 'drives' or 'constant', got '" + mode + "'");
  r.limits.torque_from_drives = mode == "drives";
  if (r.limits.torque_from_drives && r.robot.drive_file.empty())
    throw ts.error("'drives' needs the robot's drive file (key drives), which this robot has not");
  if (r.limits.torque_from_drives)
    for (const auto& j : r.robot.joints)
      if (j.drive.torque_speed.empty())
        throw ts.error("the drive file " + r.robot.drive_file + " has no torque_speed_curve for " + j.name);
}

}  // namespace

void read_joint_limits(const YamlNode& n, const std::string& scenario_file, RobotSetup& r, bool torque_required) {
  const YamlNode lim = n["limits"];
  lim.expect_keys({"velocity_rad_s", "velocity_deg_s", "acceleration_rad_s2", "acceleration_deg_s2", "jerk_rad_s3",
                   "jerk_deg_s3", "torque_N_m", "torque_speed", "joint_limits_yaml"});
  std::map<std::string, MoveItJoint> moveit;
  std::string yaml_file;
  if (lim.has("joint_limits_yaml")) {
    yaml_file = fields::path_beside(lim["joint_limits_yaml"], scenario_file);
    moveit = read_moveit_limits(yaml_file);
  }
  read_kind(lim, 0, "velocity_rad_s", "velocity_deg_s", yaml_file, moveit, r);
  read_kind(lim, 1, "acceleration_rad_s2", "acceleration_deg_s2", yaml_file, moveit, r);
  read_kind(lim, 2, "jerk_rad_s3", "jerk_deg_s3", yaml_file, moveit, r);
  read_torque(lim, r, torque_required);
  read_torque_speed(lim, r);
}

}  // namespace cograsp::scenario
