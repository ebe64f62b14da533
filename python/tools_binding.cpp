#include "python/tools_binding.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>
#include <utility>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "python/conversions.hpp"
#include "python/errors.hpp"
#include "python/plan_binding.hpp"
#include "python/scenario_binding.hpp"
#include "sim/bench/sil_bench.hpp"
#include "sim/campaign/campaign_files.hpp"
#include "sim/campaign/campaign_summary.hpp"
#include "tables/compiler/table_compiler.hpp"

namespace py = pybind11;

namespace cograsp::python {
namespace {

// Library errors that are not bad input (no layout within the tolerances, a SIL run that fails):
// the CLI's exit code 1.
template <class F>
auto as_check(F&& f) {
  try {
    return f();
  } catch (const io::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw CheckFailed(e.what());
  }
}

py::dict compile_table(const std::filesystem::path& dir, double position_tol, double velocity_tol,
                       double acceleration_tol, int max_gap, bool progress) {
  for (const double tol : {position_tol, velocity_tol, acceleration_tol})
    if (!(tol > 0 && std::isfinite(tol))) throw py::value_error("tolerances must be finite numbers > 0");
  if (max_gap < 1 || max_gap > static_cast<int>(tables::kMaxKnotGap))
    throw py::value_error("max_gap: must be from 1 to " + std::to_string(tables::kMaxKnotGap) + " samples");
  const tables::Tolerances t = tables::motion_tolerances(position_tol, velocity_tol, acceleration_tol);
  const auto hook = progress_hook(progress, "table");
  const tables::CompileResult r = without_gil([&] {
    return as_check(
        [&] { return tables::compile_plan_directory(dir.string(), t, hook, static_cast<std::uint32_t>(max_gap)); });
  });
  return py::dict(py::arg("table") = (dir / "table.bin").string(), py::arg("source") = (dir / "table.cpp").string(),
                  py::arg("bytes") = r.table.size(), py::arg("knots") = r.layout.knots.size(),
                  py::arg("largest_knot_gap") = r.layout.largest_gap(), py::arg("extra_orders") = r.layout.extra_orders,
                  py::arg("worst_error_of_tolerance") = r.error.worst_ratio(t, true),
                  py::arg("candidates_tried") = r.candidates_tried, py::arg("report") = r.report);
}

// The file of `scenario` that the plan in `plan` must have been made for (require_plan_scenario).
std::string scenario_file_of(py::handle scenario, const planner::PlanDirectory& plan) {
  if (!py::isinstance<Scenario>(scenario)) return py::str(py::module_::import("os").attr("fspath")(scenario));
  const Scenario& s = scenario.cast<const Scenario&>();
  if (!s.file.empty()) return s.file;
  if (io::read_text(plan.scenario_file()) != s.text)
    throw io::input_error("<dict>", 0, "", "not the scenario of the plan in " + plan.dir);
  return plan.scenario_file();
}

py::dict sil(py::handle scenario, const std::filesystem::path& plan_dir,
             const std::optional<std::filesystem::path>& out, double hold_s, std::optional<double> geometric_error_m,
             std::uint64_t error_seed, std::optional<double> friction, std::optional<double> object_mass_kg,
             bool record, double time_limit_s, bool progress, const std::optional<std::string>& grasp_control,
             const std::optional<std::string>& plant, double integration_tolerance) {
  const planner::PlanDirectory plan = planner::read_plan_directory(plan_dir.string());
  planner::require_plan_scenario(scenario_file_of(scenario, plan), plan);
  if (!(hold_s >= 0)) throw py::value_error("hold_s: must be >= 0");
  if (geometric_error_m && !(*geometric_error_m >= 0)) throw py::value_error("geometric_error_m: must be >= 0");
  if (friction && !(*friction >= 0)) throw py::value_error("friction: must be >= 0");
  if (object_mass_kg && !(*object_mass_kg > 0)) throw py::value_error("object_mass_kg: must be > 0");
  if (!(time_limit_s > 0)) throw py::value_error("time_limit_s: must be > 0");
  if (grasp_control && *grasp_control != "paper" && *grasp_control != "regulated")
    throw py::value_error("grasp_control: '" + *grasp_control + "' is not paper or regulated");
  if (plant && *plant != "ideal" && *plant != "realistic")
    throw py::value_error("plant: '" + *plant + "' is not ideal or realistic");
  if (!(integration_tolerance >= sim::kIntegrationToleranceMin &&
        integration_tolerance <= sim::kIntegrationToleranceMax))
    throw py::value_error("integration_tolerance: must be from 1e-12 to 1e-4");
  sim::SilOptions o;
  o.integration_tolerance = integration_tolerance;
  if (plant) o.plant = *plant == "ideal" ? scenario::PlantModel::ideal : scenario::PlantModel::realistic;
  if (grasp_control)
    o.grasp_control =
        *grasp_control == "paper" ? scenario::GraspControlLaw::paper : scenario::GraspControlLaw::regulated;
  o.hold_s = hold_s;
  o.wall_time_limit_s = time_limit_s;
  o.geometric_error_m = geometric_error_m.value_or(-1);
  o.error_seed = error_seed;
  o.friction_coefficient = friction;
  o.object_mass_kg = object_mass_kg;
  o.record_replay = record;
  o.progress = progress_hook(progress, "sil");
  const sim::SilResult r = without_gil([&] {
    sim::SilResult result = as_check([&] { return sim::run_sil(plan, o); });
    if (out) sim::write_sil(out->string(), result);
    return result;
  });
  py::dict summary = to_python(r.summary);
  summary["held"] = r.held;
  return summary;
}

// `cograsp sweep`: the Python thread keeps its GIL released while the runs go on and looks for
// Ctrl-C every 0.1 s; the workers never touch Python.
py::dict sweep(py::handle scenario, const std::filesystem::path& plan_dir, std::uint64_t runs,
               const std::optional<std::filesystem::path>& out, std::uint64_t seed, int jobs, std::pair<int, int> shard,
               double hold_s, std::optional<double> geometric_error_m, bool progress) {
  const planner::PlanDirectory plan = planner::read_plan_directory(plan_dir.string());
  campaign::CampaignSpec spec;
  spec.scenario_file = scenario_file_of(scenario, plan);
  spec.plan_dir = plan_dir.string(), spec.runs = runs, spec.seed = seed;
  spec.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spec.shard = shard.first, spec.shards = shard.second, spec.hold_s = hold_s;
  if (!(hold_s >= 0)) throw py::value_error("hold_s: must be >= 0");
  if (geometric_error_m && !(*geometric_error_m >= 0)) throw py::value_error("geometric_error_m: must be >= 0");
  spec.geometric_error_m = geometric_error_m.value_or(-1);
  campaign::Campaign c = campaign::plan_campaign(spec);
  const auto say = [progress](std::uint64_t done, std::uint64_t total, std::uint64_t held) {
    if (progress)
      std::fprintf(stderr, "sweep: %llu/%llu runs, %llu held\n", static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(total), static_cast<unsigned long long>(held));
  };
  const bool complete = without_gil([&] {
    return campaign::run_campaign(spec, c, say, [] {
      py::gil_scoped_acquire gil;
      return PyErr_CheckSignals() == 0;
    });
  });
  if (!complete) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals raised
  if (out) campaign::write_campaign(out->string(), c);
  return to_python(campaign::campaign_summary(c)).cast<py::dict>();
}

}  // namespace

void bind_tools(py::module_& m) {
  m.def(
      "verify", [](const std::filesystem::path& dir) { return verify_directory(dir.string()); }, py::arg("plan_dir"),
      "`cograsp verify DIR`: a plan directory's trajectory re-checked against every limit. A dict: passed, "
      "worst, uses (constraint, worst, at_t), report.");
  m.def("compile_table", &compile_table, py::arg("plan_dir"), py::arg("position_tol") = 1e-6,
        py::arg("velocity_tol") = 1e-4, py::arg("acceleration_tol") = 1e-2, py::arg("max_gap") = 64,
        py::arg("progress") = false,
        "`cograsp table compile DIR`: the plan into DIR/table.bin and DIR/table.cpp, the smallest layout whose "
        "interpolation stays within the tolerances [rad, m; rad/s, m/s; rad/s², m/s²], knots at most max_gap "
        "samples apart (1: a knot at every sample, read in place). Raises CheckFailed when none does.");
  m.def("sil", &sil, py::arg("scenario"), py::arg("plan_dir"), py::arg("out") = py::none(), py::arg("hold_s") = 0.3,
        py::arg("geometric_error_m") = py::none(), py::arg("error_seed") = sim::kDefaultErrorSeed,
        py::arg("friction") = py::none(), py::arg("object_mass_kg") = py::none(), py::arg("record") = false,
        py::arg("time_limit_s") = 3600.0, py::arg("progress") = false, py::arg("grasp_control") = py::none(),
        py::arg("plant") = py::none(), py::arg("integration_tolerance") = 1e-6,
        "`cograsp sil`: the plan's table on the firmware controller against the simulated robots, box and "
        "contacts. scenario: the plan's (file name or Scenario); out: where sil.csv and summary.json go (None: "
        "nowhere). Returns summary.json's content as a dict, with 'held'.");
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("plan_dir"), py::arg("runs"), py::arg("out") = py::none(),
        py::arg("seed") = 1, py::arg("jobs") = 0, py::arg("shard") = std::pair<int, int>{1, 1}, py::arg("hold_s") = 0.3,
        py::arg("geometric_error_m") = py::none(), py::arg("progress") = false,
        "`cograsp sweep`: `runs` SIL runs of the plan, run i's uncertainties drawn from the scenario's sweep "
        "block by (seed, i); jobs: runs at a time (0: every core); shard (K, M): only the indices i % M == K - 1. "
        "out: where runs.csv, envelope.csv, campaign.json, timing.csv and summary.json go. Returns summary.json's "
        "content as a dict.");
}

}  // namespace cograsp::python
