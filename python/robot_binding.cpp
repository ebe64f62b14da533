#include "python/robot_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <optional>

#include "planner_host/robot/load_urdf.hpp"
#include "planner_host/robot/model_report.hpp"
#include "python/conversions.hpp"

namespace py = pybind11;

namespace cograsp::python {
namespace {

Robot from_urdf(const std::filesystem::path& urdf, const std::string& base, const std::string& tip,
                const std::optional<std::filesystem::path>& drives) {
  Robot r;
  r.description = robot::load_robot(urdf.string(), base, tip, drives ? drives->string() : "");
  r.with_drives = drives.has_value();
  // What the CLI prints as "model: warning: ..." (accepted input worth a word).
  for (const std::string& w : r.description.warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
  return r;
}

// The model at (q, qd, qdd), each a vector of one value per joint (qd, qdd: zero when None).
robot::ModelState evaluate(const Robot& r, py::handle q, py::handle qd, py::handle qdd, py::handle gravity) {
  const std::size_t n = r.description.joints.size();
  robot::ModelQuery query;
  query.q = doubles(q, "q [rad]", n);
  if (!qd.is_none()) query.qd = doubles(qd, "qd [rad/s]", n);
  if (!qdd.is_none()) query.qdd = doubles(qdd, "qdd [rad/s²]", n);
  if (!gravity.is_none()) {
    const std::vector<double> g = doubles(gravity, "gravity_m_s2", 3);
    query.gravity_m_s2 = {g[0], g[1], g[2]};
  }
  query.drives = r.with_drives ? robot::DriveModel::with_drives : robot::DriveModel::rigid_bodies;
  return robot::evaluate_model(r.description, query);
}

std::vector<double> joint_values(const Robot& r, double robot::JointLimits::*field) {
  std::vector<double> out;
  for (const auto& j : r.description.joints) out.push_back(j.limits.*field);
  return out;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<Robot>(m, "Robot", "A serial chain from a URDF, with its drives' data when a drive file is given.")
      .def_static("from_urdf", &from_urdf, py::arg("urdf"), py::arg("base"), py::arg("tip"),
                  py::arg("drives") = py::none(),
                  "The chain from link `base` to link `tip` of a URDF file; `drives`: a drive file (rotor "
                  "inertia, friction; docs/robot-model.md), else rigid bodies only. Raises ValueError naming the "
                  "file and element.")
      .def_property_readonly("name", [](const Robot& r) { return r.description.name; })
      .def_property_readonly("urdf", [](const Robot& r) { return r.description.urdf_file; })
      .def_property_readonly("drives",
                             [](const Robot& r) -> py::object {
                               if (!r.with_drives) return py::none();
                               return py::str(r.description.drive_file);
                             })
      .def_property_readonly("base", [](const Robot& r) { return r.description.base_link; })
      .def_property_readonly("tip", [](const Robot& r) { return r.description.tip_link; })
      .def_property_readonly(
          "joints", [](const Robot& r) { return r.description.joints.size(); }, "Number of joints n.")
      .def_property_readonly("joint_names",
                             [](const Robot& r) {
                               std::vector<std::string> out;
                               for (const auto& j : r.description.joints) out.push_back(j.name);
                               return out;
                             })
      .def_property_readonly(
          "lower_rad", [](const Robot& r) { return joint_values(r, &robot::JointLimits::lower_rad); },
          "URDF lower joint limits [rad] (-inf for continuous joints).")
      .def_property_readonly(
          "upper_rad", [](const Robot& r) { return joint_values(r, &robot::JointLimits::upper_rad); },
          "URDF upper joint limits [rad].")
      .def_property_readonly(
          "velocity_rad_s", [](const Robot& r) { return joint_values(r, &robot::JointLimits::velocity_rad_s); },
          "URDF velocity limits [rad/s].")
      .def_property_readonly(
          "effort_N_m", [](const Robot& r) { return joint_values(r, &robot::JointLimits::effort_N_m); },
          "URDF effort limits [N m].")
      .def(
          "fk",
          [](const Robot& r, py::handle q) {
            return array(evaluate(r, q, py::none(), py::none(), py::none()).fk, {4, 4});
          },
          py::arg("q"), "Tip pose in the base frame at joint positions q [rad]: a 4 x 4 homogeneous transform [m].")
      .def(
          "jacobian",
          [](const Robot& r, py::handle q) {
            const auto s = evaluate(r, q, py::none(), py::none(), py::none());
            return array(s.jacobian, {6, s.joints});
          },
          py::arg("q"),
          "Geometric Jacobian at q [rad], 6 x n: rows vx vy vz [m/s] and wx wy wz [rad/s] per joint rate, "
          "base-frame axes, at the tip origin.")
      .def(
          "rnea",
          [](const Robot& r, py::handle q, py::handle qd, py::handle qdd, py::handle g) {
            return array(evaluate(r, q, qd, qdd, g).tau, {static_cast<py::ssize_t>(r.description.joints.size())});
          },
          py::arg("q"), py::arg("qd") = py::none(), py::arg("qdd") = py::none(), py::arg("gravity_m_s2") = py::none(),
          "Inverse dynamics (recursive Newton-Euler): joint torques [N m] at q [rad], qd [rad/s], qdd [rad/s²] "
          "(None: zero), gravity [m/s²] in the base frame (default 9.81 along -z); with the drives' rotor inertia "
          "and friction when the robot has a drive file.")
      .def(
          "mass_matrix",
          [](const Robot& r, py::handle q) {
            const auto s = evaluate(r, q, py::none(), py::none(), py::none());
            return array(s.mass_matrix, {s.joints, s.joints});
          },
          py::arg("q"), "Joint-space mass matrix M(q) [kg m²], n x n (CRBA), with reflected rotor inertia if any.")
      .def(
          "gravity",
          [](const Robot& r, py::handle q, py::handle g) {
            return array(evaluate(r, q, py::none(), py::none(), g).gravity,
                         {static_cast<py::ssize_t>(r.description.joints.size())});
          },
          py::arg("q"), py::arg("gravity_m_s2") = py::none(), "Holding torques [N m] at rest at q [rad].")
      .def("__repr__", [](const Robot& r) {
        return "Robot('" + r.description.name + "', " + r.description.base_link + " -> " + r.description.tip_link +
               ", " + std::to_string(r.description.joints.size()) + " joints)";
      });
}

}  // namespace cograsp::python
