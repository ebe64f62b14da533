#include "python/conversions.hpp"

#include <pybind11/stl.h>

#include "planner_host/io/number_text.hpp"

namespace py = pybind11;

namespace cograsp::python {

py::object to_python(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(v.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(v.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(v.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(v.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(v.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& x : v) out.append(to_python(x));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (auto it = v.begin(); it != v.end(); ++it) out[py::str(it.key())] = to_python(it.value());
      return out;
    }
    default:
      throw std::logic_error("to_python: a JSON value of no known type");
  }
}

YAML::Node to_yaml(py::handle v, const std::string& origin, const std::string& path) {
  const auto where = [&] { return origin + (path.empty() ? "" : ": " + path); };
  if (py::hasattr(v, "tolist") && !py::isinstance<py::str>(v)) return to_yaml(v.attr("tolist")(), origin, path);
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(py::str(v).cast<std::string>());
  if (py::isinstance<py::float_>(v)) return YAML::Node(io::shortest_text(v.cast<double>()));
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node map(YAML::NodeType::Map);
    for (auto [key, value] : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw py::value_error(where() + ": keys must be strings, got " + py::repr(key).cast<std::string>());
      const std::string k = key.cast<std::string>();
      map[k] = to_yaml(value, origin, path.empty() ? k : path + "." + k);
    }
    return map;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (py::handle x : v) seq.push_back(to_yaml(x, origin, path + "[" + std::to_string(i++) + "]"));
    return seq;
  }
  throw py::value_error(where() + ": expected a dict, list, number, string, bool or None, got " +
                        py::str(py::type::of(v).attr("__name__")).cast<std::string>());
}

std::vector<double> doubles(py::handle value, const std::string& what, std::size_t count) {
  std::vector<double> out;
  try {
    out = py::cast<std::vector<double>>(py::module_::import("numpy").attr("asarray")(value, "float64").attr("ravel")());
  } catch (const py::error_already_set&) {
    throw py::value_error(what + ": expected a sequence of numbers");
  } catch (const py::cast_error&) {
    throw py::value_error(what + ": expected a sequence of numbers");
  }
  if (count && out.size() != count)
    throw py::value_error(what + ": expected " + std::to_string(count) + " values, got " + std::to_string(out.size()));
  return out;
}

py::array_t<double> array(const std::vector<double>& data, const std::vector<py::ssize_t>& shape) {
  py::array_t<double> out(shape);
  std::copy(data.begin(), data.end(), out.mutable_data());
  return out;
}

}  // namespace cograsp::python
