#include "python/scenario_binding.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "planner_host/scenario/joint_scenario.hpp"
#include "python/conversions.hpp"
#include "python/errors.hpp"

namespace py = pybind11;

namespace cograsp::python {
namespace {

// The file names a scenario holds (a robot's urdf, drives and limits.joint_limits_yaml; the path's
// waypoints_file), made absolute from base_dir, so that the document means the same beside a plan.
void absolute_file_names(YAML::Node document, const std::filesystem::path& base_dir) {
  if (!document.IsMap()) return;
  const auto fix = [&](YAML::Node map, const char* key) {
    if (!map.IsMap()) return;
    YAML::Node n = map[key];
    if (!n || !n.IsScalar()) return;
    const std::filesystem::path p(n.Scalar());
    if (p.is_relative()) n = (base_dir / p).lexically_normal().string();
  };
  const auto robot = [&](YAML::Node r) {
    fix(r, "urdf"), fix(r, "drives");
    if (r.IsMap() && r["limits"]) fix(r["limits"], "joint_limits_yaml");
  };
  if (document["robot"]) robot(document["robot"]);
  if (document["robots"] && document["robots"].IsSequence())
    for (std::size_t i = 0; i < document["robots"].size(); ++i) robot(document["robots"][i]);
  if (document["path"]) fix(document["path"], "waypoints_file");
}

std::shared_ptr<Scenario> make(const io::YamlNode& root, std::string file, std::string text) {
  auto s = std::make_shared<Scenario>();
  s->file = std::move(file);
  s->text = std::move(text);
  s->mode = scenario::scenario_mode(root);
  s->task = without_gil([&] { return planner::load_plan_task(root); });
  return s;
}

std::shared_ptr<Scenario> load(py::handle source, const std::optional<std::filesystem::path>& base_dir) {
  if (py::isinstance<py::dict>(source)) {
    const std::filesystem::path base = base_dir ? *base_dir : std::filesystem::current_path();
    return scenario_from_document(to_yaml(source, "<dict>"), "<dict>", base.string());
  }
  if (!py::isinstance<py::str>(source) && !py::hasattr(source, "__fspath__"))
    throw py::type_error("load_scenario: expected a file name (str or os.PathLike) or a dict");
  const std::string file = py::str(py::module_::import("os").attr("fspath")(source)).cast<std::string>();
  return make(io::YamlNode::load_file(file), file, "");
}

}  // namespace

std::shared_ptr<Scenario> scenario_from_document(YAML::Node document, const std::string& origin,
                                                 const std::string& base_dir) {
  absolute_file_names(document, base_dir);
  YAML::Emitter text;
  text << document;
  return make(io::YamlNode(document, origin, ""), "", std::string(text.c_str()) + "\n");
}

void bind_scenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(
      m, "Scenario", "A validated scenario (docs/scenario.md): a cooperative grasp or a joint-space path.")
      .def_property_readonly("name", [](const Scenario& s) { return s.task->name(); })
      .def_property_readonly(
          "mode", [](const Scenario& s) { return s.mode; }, "cooperative_grasp or joint_space.")
      .def_property_readonly(
          "file",
          [](const Scenario& s) -> py::object {
            if (s.file.empty()) return py::none();
            return py::str(s.file);
          },
          "The file it was read from (None for a dict).")
      .def_property_readonly(
          "yaml", [](const Scenario& s) { return s.text; },
          "For a scenario from a dict: the YAML document written beside its plans.")
      .def_property_readonly("robots", [](const Scenario& s) { return s.task->robots(); })
      .def_property_readonly(
          "grid",
          [](const Scenario& s) {
            const auto& p = s.task->settings();
            return py::make_tuple(p.N_s, p.N_z, p.N_ch);
          },
          "The planner's grid (N_s, N_z, N_ch).")
      .def_property_readonly("period_s", [](const Scenario& s) { return s.task->settings().period_s; })
      .def("__repr__", [](const Scenario& s) {
        return "Scenario('" + s.task->name() + "', " + s.mode + (s.file.empty() ? "" : ", " + s.file) + ")";
      });
  m.def("load_scenario", &load, py::arg("source"), py::arg("base_dir") = py::none(),
        "Reads and validates a scenario from a YAML file or from a dict of the same shape (file names in a dict "
        "are relative to `base_dir`, default the current directory). Raises ValueError naming the file (or "
        "<dict>), line and key.");
}

}  // namespace cograsp::python
