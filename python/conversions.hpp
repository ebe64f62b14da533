// Between Python objects and the libraries' types: JSON documents, YAML documents built from dicts,
// and NumPy arrays of doubles.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cograsp::python {

pybind11::object to_python(const nlohmann::json& value);

// A dict (lists, tuples, NumPy arrays, numbers, strings, booleans, None inside) as the YAML document
// a scenario file would hold; numbers in their shortest exact text. Throws ValueError naming the key
// path of anything else (`origin` says whose it is).
YAML::Node to_yaml(pybind11::handle value, const std::string& origin, const std::string& path = "");

// `count` doubles from a sequence or array (count 0: any); ValueError names `what` otherwise.
std::vector<double> doubles(pybind11::handle value, const std::string& what, std::size_t count = 0);

// Row-major data as a float64 array of the given shape (copied).
pybind11::array_t<double> array(const std::vector<double>& data, const std::vector<pybind11::ssize_t>& shape);

}  // namespace cograsp::python
