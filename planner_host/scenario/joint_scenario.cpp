#include "planner_host/scenario/joint_scenario.hpp"

#include <cmath>

#include "planner_host/io/number_text.hpp"
#include "planner_host/scenario/fields.hpp"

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
  path.expect_keys({"interpolation", "waypoints_rad", "waypoints_deg"});
  if (path.has("interpolation")) {
    const YamlNode i = path["interpolation"];
    s.interpolation = i.as_string();
    if (s.interpolation != "linear" && s.interpolation != "quintic_spline")
      throw i.error("expected linear or quintic_spline, got '" + s.interpolation + "'");
  }
  const char* key = fields::pick(path, "waypoints_rad", "waypoints_deg");
  const YamlNode w = path[key];
  w.expect_sequence(2);
  if (s.interpolation == "linear" && w.size() != 2)
    throw w.error(
        "a linear path joins exactly two waypoints (the robot would have to stop at every corner); use quintic_spline");
  for (std::size_t k = 0; k < w.size(); ++k) {
    Vec6 q = fields::read_vec6(w.at(k));
    for (int j = 0; j < 6; ++j) {
      if (key == std::string("waypoints_deg")) q[j] *= M_PI / 180;
      const auto& l = s.robot.robot.joints[j].limits;
      if (q[j] < l.lower_rad || q[j] > l.upper_rad)
        throw w.at(k).at(j).error("outside the range of " + s.robot.robot.joints[j].name + ", " +
                                  io::shortest_text(l.lower_rad) + " to " + io::shortest_text(l.upper_rad) +
                                  " rad in " + s.robot.robot.urdf_file);
    }
    if (k > 0) {
      double d2 = 0;
      for (int j = 0; j < 6; ++j) d2 += (q[j] - s.waypoints_rad.back()[j]) * (q[j] - s.waypoints_rad.back()[j]);
      if (!(std::sqrt(d2) >= 1e-6))  // the path's parameter runs along it: no length, no path
        throw w.at(k).error("the same configuration as waypoint " + std::to_string(k - 1) + " (within 1 µrad)");
    }
    s.waypoints_rad.push_back(q);
  }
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
