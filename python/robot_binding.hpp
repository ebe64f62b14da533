// cograsp.Robot: a URDF chain with its optional drive file, and the shared model on NumPy arrays.
#pragma once

#include <pybind11/pybind11.h>

#include "planner_host/robot/robot_description.hpp"

namespace cograsp::python {

struct Robot {
  robot::RobotDescription description;
  bool with_drives = false;
};

void bind_robot(pybind11::module_& m);

}  // namespace cograsp::python
