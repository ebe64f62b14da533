// plan_joint_path's arguments as the joint-space scenario document they stand for, read by the
// scenario loader itself, so that they are checked as a scenario file is; its errors name the
// arguments (j_max[2], waypoints[1][0], grid[0] (N_s), ...) instead of the document's keys.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "python/robot_binding.hpp"
#include "python/scenario_binding.hpp"

namespace cograsp::python {

struct JointPathArguments {
  const Robot& robot;
  pybind11::handle waypoints, v_max, a_max, j_max, tau_max;
  std::string interpolation;
  pybind11::object grid;
  double period_s;
  pybind11::handle power_W, gravity_m_s2;
};

std::shared_ptr<Scenario> joint_path_scenario(const JointPathArguments& a);

// A loader message about the document, with its key path turned into the argument's name.
std::string name_arguments(const std::string& message);

}  // namespace cograsp::python
