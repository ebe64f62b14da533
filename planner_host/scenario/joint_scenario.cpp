#include "planner_host/scenario/joint_scenario.hpp"

#include <cmath>

#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/scenario/fields.hpp"
#include "planner_host/scenario/waypoints_file.hpp"

namespace cograsp::scenario {

using io::YamlNode;

std::string scenario_mode(const std::string& file) {
  return scenario_mode(YamlNode::load_file(file));
}

std::string scenario_mode(const YamlNode& root) {
  root.expect_map();
  if (!root.has("mode")) return "cooperative_grasp";
  const YamlNode m = root["mode"];
  const std::string mode = m.as_string();
  if (mode != "cooperative_grasp" && mode != "joint_space")
    throw m.error("expected cooperative_grasp or joint_space, got '" + mode + "'");
  return mode;
}

namespace {

// Appends a waypoint after checking it: within the joint ranges, apart from the one before it.
// `error(joint, message)` locates a refusal (joint -1: the whole waypoint).
template <class Error>
void add_waypoint(JointScenario& s, const JointValues& q, const Error& error) {
  const int joints = s.robot.joints();
  for (int j = 0; j < joints; ++j) {
    const auto& l = s.robot.robot.joints[j].limits;
    if (q[j] < l.lower_rad || q[j] > l.upper_rad)
      throw error(j, "outside the range of " + s.robot.robot.joints[j].name + ", " + io::shortest_text(l.lower_rad) +
                         " to " + io::shortest_text(l.upper_rad) + " rad in " + s.robot.robot.urdf_file);
  }
  if (!s.waypoints_rad.empty()) {
    double d2 = 0;
    for (int j = 0; j < joints; ++j) d2 += (q[j] - s.waypoints_rad.back()[j]) * (q[j] - s.waypoints_rad.back()[j]);
    if (!(std::sqrt(d2) >= 1e-6))  // the path's parameter runs along it: no length, no path
      throw error(
          -1, "the same configuration as waypoint " + std::to_string(s.waypoints_rad.size() - 1) + " (within 1 µrad)");
  }
  s.waypoints_rad.push_back(q);
}

}  // namespace

JointScenario load_joint_scenario(const std::string& file) {
  return load_joint_scenario(YamlNode::load_file(file));
}

JointScenario load_joint_scenario(const YamlNode& root) {
  const std::string& file = root.file();
  root.expect_keys({"scenario", "mode", "description", "gravity_m_s2", "robot", "path", "power_W", "planner"});
  JointScenario s;
  s.file = file;
  s.name = root["scenario"].as_string();
  if (root["mode"].as_string() != "joint_space") throw root["mode"].error("expected joint_space");
  if (root.has("gravity_m_s2")) s.gravity_m_s2 = fields::read_vec3(root["gravity_m_s2"]);
  s.robot = fields::read_robot(root["robot"], file, false);
  const YamlNode path = root["path"];
  path.expect_keys({"interpolation", "waypoints_rad", "waypoints_deg", "waypoints_file", "fit_tolerance_rad"});
  if (path.has("interpolation")) {
    const YamlNode i = path["interpolation"];
    s.interpolation = i.as_string();
    if (s.interpolation != "linear" && s.interpolation != "quintic_spline")
      throw i.error("expected linear or quintic_spline, got '" + s.interpolation + "'");
  }
  if (path.has("waypoints_file")) {
    if (path.has("waypoints_rad") || path.has("waypoints_deg"))
      throw path.error("give the waypoints once: waypoints_file, waypoints_rad or waypoints_deg");
    const std::string csv = fields::path_beside(path["waypoints_file"], file);
    const WaypointRows rows = read_waypoints_file(csv, s.robot.robot);
    if (rows.q_rad.size() < 2)
      throw path["waypoints_file"].error(csv + " has " + std::to_string(rows.q_rad.size()) + " rows; a path needs 2");
    for (std::size_t k = 0; k < rows.q_rad.size(); ++k)
      add_waypoint(s, rows.q_rad[k], [&](int j, const std::string& m) {
        return io::input_error(csv, rows.line[k], j >= 0 ? s.robot.robot.joints[j].name : "", m);
      });
  } else {
    const char* key = fields::pick(path, "waypoints_rad", "waypoints_deg");
    const YamlNode w = path[key];
    w.expect_sequence(2);
    for (std::size_t k = 0; k < w.size(); ++k) {
      JointValues q = fields::read_joint_values(w.at(k), s.robot.joints());
      if (key == std::string("waypoints_deg"))
        for (double& x : q) x *= M_PI / 180;
      add_waypoint(s, q,
                   [&](int j, const std::string& m) { return j >= 0 ? w.at(k).at(j).error(m) : w.at(k).error(m); });
    }
  }
  if (path.has("fit_tolerance_rad")) {
    if (s.interpolation != "quintic_spline") throw path["fit_tolerance_rad"].error("a fit is a quintic_spline's");
    s.fit_tolerance_rad = fields::positive(path["fit_tolerance_rad"]);
  }
  if (s.interpolation == "linear" && s.waypoints_rad.size() != 2)
    throw path.error(
        "a linear path joins exactly two waypoints (the robot would have to stop at every corner); use quintic_spline");
  if (root.has("power_W")) {
    const YamlNode p = root["power_W"];
    p.expect_keys({"min", "max"});
    s.has_power = true;
    s.power_min_W = p["min"].as_double();
    s.power_max_W = p["max"].as_double();
    if (!(s.power_min_W < 0 && s.power_max_W > 0)) throw p.error("expected min < 0 < max");
  }
  fields::read_planner(root, s.planner);
  return s;
}

}  // namespace cograsp::scenario
