// The drive file: motor-side data that URDF has no place for. Schema in docs/robot-model.md.
#include <cmath>
#include <cstdlib>
#include <set>

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/robot/load_urdf.hpp"

namespace cograsp::robot {
namespace {

double positive(const io::YamlNode& n) {
  const double v = n.as_double();
  if (!(v > 0)) throw n.error("must be > 0, got " + n.as_string());
  return v;
}

double non_negative(const io::YamlNode& n) {
  const double v = n.as_double();
  if (v < 0) throw n.error("must be >= 0, got " + n.as_string());
  return v;
}

DriveData read_drive(const io::YamlNode& n) {
  n.expect_keys({"gear_ratio", "rotor_inertia_kg_m2", "viscous_friction_N_m_s_per_rad", "coulomb_friction_N_m",
                 "torque_speed_curve", "torque_bandwidth_hz", "gear_stiffness_N_m_per_rad",
                 "gear_damping_N_m_s_per_rad"});
  DriveData d;
  const io::YamlNode g = n["gear_ratio"];
  d.gear_ratio = g.as_double();
  if (!(std::abs(d.gear_ratio) > 0))
    throw g.error("must be non-zero (its sign gives the direction), got " + g.as_string());
  d.rotor_inertia_kg_m2 = positive(n["rotor_inertia_kg_m2"]);
  d.viscous_N_m_s_per_rad = non_negative(n["viscous_friction_N_m_s_per_rad"]);
  const io::YamlNode c = n["coulomb_friction_N_m"];
  const std::vector<double> tc = c.as_doubles(2);
  if (tc[0] < 0 || tc[1] > 0) throw c.error("expected [positive >= 0, negative <= 0]");
  d.coulomb_positive_N_m = tc[0];
  d.coulomb_negative_N_m = tc[1];
  if (n.has("torque_bandwidth_hz")) d.torque_bandwidth_hz = positive(n["torque_bandwidth_hz"]);
  if (n.has("gear_stiffness_N_m_per_rad")) d.gear_stiffness_N_m_per_rad = positive(n["gear_stiffness_N_m_per_rad"]);
  if (n.has("gear_damping_N_m_s_per_rad")) d.gear_damping_N_m_s_per_rad = non_negative(n["gear_damping_N_m_s_per_rad"]);
  if (n.has("torque_speed_curve")) {
    const io::YamlNode curve = n["torque_speed_curve"];
    curve.expect_sequence(1);
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const io::YamlNode p = curve.at(i);
      const std::vector<double> st = p.as_doubles(2);
      if (st[0] < 0 || !(st[1] > 0)) throw p.error("expected [speed_rad_s >= 0, torque_N_m > 0]");
      if (!d.torque_speed.empty() && !(st[0] > d.torque_speed.back().speed_rad_s))
        throw p.error("speeds must increase along the curve");
      d.torque_speed.push_back({st[0], st[1]});
    }
    if (d.torque_speed.front().speed_rad_s != 0) throw curve.at(0).error("the curve must start at speed 0");
  }
  return d;
}

}  // namespace

void load_drive_file(const std::string& drive_file, RobotDescription& robot) {
  const io::YamlNode root = io::YamlNode::load_file(drive_file);
  root.expect_keys({"robot", "source", "joints"});
  if (root.has("robot")) {
    const io::YamlNode name = root["robot"];
    if (name.as_string() != robot.name)
      throw name.error("drive file is for robot '" + name.as_string() + "', the URDF is '" + robot.name + "'");
  }
  const io::YamlNode joints = root["joints"];
  // A robot's drive file also serves a chain of fewer of its joints (a joint-space path of the arm
  // up to its wrist): only a key that is no joint of the URDF at all is refused.
  const std::set<std::string> known(robot.urdf_joints.begin(), robot.urdf_joints.end());
  for (const std::string& key : joints.keys())  // first: a key that is no joint name (or no name)
    if (!known.count(key)) throw joints[key].error(std::string("no such joint in ").append(robot.urdf_file));
  for (JointDescription& j : robot.joints) {
    if (!joints.has(j.name))
      throw joints.error("no drive for joint '" + j.name + "' of " + robot.urdf_file + " (chain " + robot.base_link +
                         " -> " + robot.tip_link + ")");
    j.drive = read_drive(joints[j.name]);
    j.has_drive = true;
  }
  robot.drive_file = drive_file;
}

}  // namespace cograsp::robot
