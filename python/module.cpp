// The compiled part of the Python package `cograsp` (python/cograsp/__init__.py is its front).
#include <pybind11/pybind11.h>

#include "planner_host/planner/freed_memory.hpp"
#include "python/errors.hpp"
#include "python/plan_binding.hpp"
#include "python/robot_binding.hpp"
#include "python/scenario_binding.hpp"
#include "python/tools_binding.hpp"

PYBIND11_MODULE(_cograsp, m) {
  cograsp::planner::keep_freed_memory();
  m.doc() = "cograsp: time-optimal jerk-limited path following (DP3) and cooperative grasping";
  m.attr("__version__") = COGRASP_VERSION;
  cograsp::python::bind_errors(m);
  cograsp::python::bind_robot(m);
  cograsp::python::bind_scenario(m);
  cograsp::python::bind_plan(m);
  cograsp::python::bind_tools(m);
}
