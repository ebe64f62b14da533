#include "python/errors.hpp"

#include <yaml-cpp/exceptions.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan.hpp"

namespace py = pybind11;

namespace cograsp::python {

void bind_errors(py::module_& m) {
  static py::exception<planner::Infeasibility> infeasible(m, "PlanInfeasible", PyExc_RuntimeError);
  infeasible.doc() = "No feasible motion: the message names the path parameter s and the constraint.";
  static py::exception<CheckFailed> check_failed(m, "CheckFailed", PyExc_RuntimeError);
  check_failed.doc() = "A table or SIL check failed (the CLI's exit code 1).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const planner::Infeasibility& e) {
      infeasible(e.what());
    } catch (const CheckFailed& e) {
      check_failed(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      const std::string message = e.path1().string() + ": " + e.code().message();
      PyErr_SetString(PyExc_OSError, message.c_str());
    } catch (const YAML::Exception& e) {
      const std::string message = std::string("YAML input: ") + e.what();
      PyErr_SetString(PyExc_ValueError, message.c_str());
    }
  });
}

std::function<void(const std::string&)> progress_hook(bool print, const std::string& prefix) {
  return [print, prefix](const std::string& message) {
    if (print) std::cerr << prefix << ": " << message << '\n';
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

}  // namespace cograsp::python
