// The tools that take a plan directory: `cograsp verify`, `cograsp table compile`, `cograsp sil`.
#pragma once

#include <pybind11/pybind11.h>

namespace cograsp::python {

void bind_tools(pybind11::module_& m);

}  // namespace cograsp::python
