#include "python/joint_path_document.hpp"

#include <pybind11/stl.h>

#include <filesystem>
#include <utility>

#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "python/conversions.hpp"

namespace py = pybind11;

namespace cograsp::python {
namespace {

constexpr const char* kOrigin = "plan_joint_path";

// Document key path -> argument, longest first where one is the prefix of another.
const std::pair<const char*, const char*> kArgumentOf[] = {
    {"robot.limits.velocity_rad_s", "v_max"},
    {"robot.limits.acceleration_rad_s2", "a_max"},
    {"robot.limits.jerk_rad_s3", "j_max"},
    {"robot.limits.torque_N_m", "tau_max"},
    {"robot.tip_link", "robot"},
    {"path.waypoints_rad", "waypoints"},
    {"path.interpolation", "interpolation"},
    {"planner.N_s", "grid[0] (N_s)"},
    {"planner.N_z", "grid[1] (N_z)"},
    {"planner.N_ch", "grid[2] (N_ch)"},
    {"planner.period_s", "period"},
    {"power_W", "power_W"},
    {"gravity_m_s2", "gravity_m_s2"},
};

// One limit for all joints (a number) or one per joint.
YAML::Node per_joint(py::handle v, std::size_t joints, const char* what) {
  // NumPy scalars and 0-d arrays count as numbers.
  const py::object x = py::hasattr(v, "tolist") ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
  if (py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (std::size_t j = 0; j < joints; ++j) seq.push_back(to_yaml(x, kOrigin, what));
    return seq;
  }
  return to_yaml(x, kOrigin, what);
}

YAML::Node document(const JointPathArguments& a) {
  YAML::Node d(YAML::NodeType::Map);
  d["scenario"] = "joint path";
  d["mode"] = "joint_space";
  if (!a.gravity_m_s2.is_none()) d["gravity_m_s2"] = to_yaml(a.gravity_m_s2, kOrigin, "gravity_m_s2");
  const robot::RobotDescription& r = a.robot.description;
  YAML::Node robot(YAML::NodeType::Map);
  robot["name"] = r.name;
  robot["urdf"] = std::filesystem::absolute(r.urdf_file).string();
  if (a.robot.with_drives) robot["drives"] = std::filesystem::absolute(r.drive_file).string();
  robot["base_link"] = r.base_link;
  robot["tip_link"] = r.tip_link;
  YAML::Node limits(YAML::NodeType::Map);
  limits["velocity_rad_s"] = per_joint(a.v_max, r.joints.size(), "v_max");
  limits["acceleration_rad_s2"] = per_joint(a.a_max, r.joints.size(), "a_max");
  limits["jerk_rad_s3"] = per_joint(a.j_max, r.joints.size(), "j_max");
  if (!a.tau_max.is_none()) limits["torque_N_m"] = per_joint(a.tau_max, r.joints.size(), "tau_max");
  robot["limits"] = limits;
  d["robot"] = robot;
  YAML::Node path(YAML::NodeType::Map);
  path["interpolation"] = a.interpolation;
  path["waypoints_rad"] = to_yaml(a.waypoints, kOrigin, "waypoints");
  d["path"] = path;
  if (!a.power_W.is_none()) {
    const std::vector<double> p = doubles(a.power_W, "power_W (min, max) [W]", 2);
    d["power_W"]["min"] = io::shortest_text(p[0]);
    d["power_W"]["max"] = io::shortest_text(p[1]);
  }
  YAML::Node planner(YAML::NodeType::Map);
  if (!a.grid.is_none()) {
    doubles(a.grid, "grid (N_s, N_z, N_ch)", 3);  // three of them, each read as an integer below
    const char* keys[] = {"N_s", "N_z", "N_ch"};
    for (int i = 0; i < 3; ++i) planner[keys[i]] = to_yaml(a.grid[py::int_(i)], kOrigin, keys[i]);
  }
  planner["period_s"] = io::shortest_text(a.period_s);
  d["planner"] = planner;
  return d;
}

}  // namespace

std::string name_arguments(const std::string& message) {
  const std::string head = std::string(kOrigin) + ": ";
  if (message.rfind(head, 0) != 0) return message;
  for (const auto& [key, argument] : kArgumentOf) {
    const std::string k = key;
    if (message.compare(head.size(), k.size(), k) == 0) {
      const char next = message.size() > head.size() + k.size() ? message[head.size() + k.size()] : ':';
      if (next == ':' || next == '[' || next == '.') return head + argument + message.substr(head.size() + k.size());
    }
  }
  return message;
}

std::shared_ptr<Scenario> joint_path_scenario(const JointPathArguments& a) {
  try {
    return scenario_from_document(document(a), kOrigin, std::filesystem::current_path().string());
  } catch (const io::InputError& e) {
    throw io::InputError(name_arguments(e.what()));
  }
}

}  // namespace cograsp::python
