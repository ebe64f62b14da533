// cograsp.Plan, cograsp.plan(scenario) and cograsp.plan_joint_path(robot, waypoints, limits): DP3
// and its refinement as `cograsp plan` runs them, the trajectory at the controller period as NumPy
// arrays, the plan at any time, and the plan directory the CLI writes.
#pragma once

#include <pybind11/pybind11.h>

namespace cograsp::python {

void bind_plan(pybind11::module_& m);

// The report of `cograsp verify DIR` as a dict.
pybind11::dict verify_directory(const std::string& dir);

}  // namespace cograsp::python
