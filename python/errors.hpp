// The CLI's errors as Python exceptions, with the CLI's messages: bad input (io::InputError, a file,
// line and key named) is ValueError, no feasible motion is PlanInfeasible (s and the constraint
// named), a failed check of a table or SIL run is CheckFailed.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace cograsp::python {

// A check that failed without the input being bad (the CLI's exit code 1).
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void bind_errors(pybind11::module_& m);

// A progress hook for a long solve that runs with the GIL released: it prints to stderr with
// `prefix` when `print` is set, and raises KeyboardInterrupt (through the solve) on Ctrl-C.
std::function<void(const std::string&)> progress_hook(bool print, const std::string& prefix);

// Runs f with the GIL released.
template <class F>
auto without_gil(F&& f) {
  pybind11::gil_scoped_release release;
  return f();
}

}  // namespace cograsp::python
