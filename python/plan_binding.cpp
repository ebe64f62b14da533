#include "python/plan_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>

#include "planner_host/io/files.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/verify.hpp"
#include "python/conversions.hpp"
#include "python/errors.hpp"
#include "python/joint_path_document.hpp"
#include "python/scenario_binding.hpp"

namespace py = pybind11;

namespace cograsp::python {
namespace {

struct Plan {
  std::shared_ptr<Scenario> scenario;
  planner::PlanOptions options;
  planner::PlanResult result;
  std::vector<planner::ProfileSample> samples;  // at the controller period
  std::optional<planner::TrajectoryTable> table;

  int robots() const { return scenario->task->robots(); }
  bool contacts() const { return scenario->task->has_contacts(); }
  planner::TrajectoryLayout layout() const { return planner::trajectory_layout(*scenario->task); }
  const planner::TrajectoryTable& trajectory() {
    if (!table) {
      const std::lock_guard<std::mutex> lock(*scenario->task_mutex);
      scenario->task->restart();
      table = planner::sample_trajectory(*scenario->task, samples);
    }
    return *table;
  }
};

// Columns [first, first + count) of a row-major table of `columns` as an array rows x count.
py::array_t<double> columns(const std::vector<double>& values, std::size_t width, std::size_t first, std::size_t count,
                            bool squeeze) {
  const std::size_t rows = values.size() / width;
  std::vector<double> out;
  out.reserve(rows * count);
  for (std::size_t r = 0; r < rows; ++r)
    out.insert(out.end(), values.begin() + r * width + first, values.begin() + r * width + first + count);
  if (squeeze) return array(out, {static_cast<py::ssize_t>(rows)});
  return array(out, {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(count)});
}

// The joints' quantity `block` (0 q, 1 qd, 2 qdd, 3 qddd, 4 tau) of every robot, rows x nR.
py::array_t<double> joint_block(const std::vector<double>& values, const planner::TrajectoryLayout& l, int block) {
  const std::size_t width = l.header().size(), rows = values.size() / width;
  const int n = l.joints;
  std::vector<double> out;
  out.reserve(rows * n * l.robots);
  for (std::size_t r = 0; r < rows; ++r)
    for (int rb = 0; rb < l.robots; ++rb) {
      const auto start = values.begin() + r * width + l.joint_column(rb, block, 0);
      out.insert(out.end(), start, start + n);
    }
  return array(out, {static_cast<py::ssize_t>(rows), n * l.robots});
}

// Contact force `which` (0 normal, 1 tangential) of every robot, rows x R; None without contacts.
py::object contact_block(const std::vector<double>& values, const planner::TrajectoryLayout& l, int which) {
  if (!l.contacts) return py::none();
  const std::size_t width = l.header().size(), rows = values.size() / width;
  std::vector<double> out;
  for (std::size_t r = 0; r < rows; ++r)
    for (int rb = 0; rb < l.robots; ++rb) out.push_back(values[r * width + l.contact_column(rb, which)]);
  return array(out, {static_cast<py::ssize_t>(rows), l.robots});
}

std::vector<std::string> joint_names(const Plan& p) {
  std::vector<std::string> out;
  for (int r = 0; r < p.robots(); ++r)
    for (int j = 1; j <= p.layout().joints; ++j)
      out.push_back(std::string("r").append(std::to_string(r + 1)).append("_q").append(std::to_string(j)));
  return out;
}

std::shared_ptr<Plan> make(const std::shared_ptr<Scenario>& scenario, const planner::PlanOptions& options) {
  auto p = std::make_shared<Plan>();
  p->scenario = scenario;
  p->options = options;
  p->result = without_gil([&] { return planner::make_plan(*scenario->task, options); });
  p->samples = planner::sample_profile(p->result.profile, scenario->task->settings().period_s);
  return p;
}

planner::PlanOptions options(py::object grid, bool refine, int threads, double jerk_scale, double time_limit_s,
                             bool progress, double smoothness = planner::PlanOptions{}.smoothness_weight) {
  planner::PlanOptions o;
  if (!grid.is_none()) {
    const auto g = grid.cast<std::vector<int>>();
    if (g.size() != 3) throw py::value_error("grid: expected (N_s, N_z, N_ch)");
    const scenario::GridLimits& l = scenario::kGrid;
    const auto in = [](int v, int lo, int hi, const char* what) {
      if (v < lo || v > hi)
        throw py::value_error(std::string("grid: ") + what + " must be from " + std::to_string(lo) + " to " +
                              std::to_string(hi) + ", got " + std::to_string(v));
      return v;
    };
    o.N_s = in(g[0], l.N_s_min, l.N_s_max, "N_s");
    o.N_z = in(g[1], l.N_z_min, l.N_z_max, "N_z");
    o.N_ch = in(g[2], l.N_ch_min, l.N_ch_max, "N_ch");
  }
  if (threads < 1 || threads > 256) throw py::value_error("threads: must be from 1 to 256");
  if (!(jerk_scale > 0 && std::isfinite(jerk_scale))) throw py::value_error("jerk_scale: must be a finite number > 0");
  if (!(time_limit_s > 0)) throw py::value_error("time_limit_s: must be > 0");
  if (!(smoothness >= 0 && smoothness <= planner::kMaxSmoothnessWeight))
    throw py::value_error("smoothness: must be a number from 0 to " +
                          std::to_string(static_cast<int>(planner::kMaxSmoothnessWeight)));
  o.smoothness_weight = smoothness;
  o.refine = refine;
  o.threads = threads;
  o.jerk_scale = jerk_scale;
  o.time_limit_s = time_limit_s;
  o.progress = progress_hook(progress, "plan");
  return o;
}

// Writes the plan directory as `cograsp plan` does; a scenario from memory goes beside it.
nlohmann::json write(Plan& p, const std::filesystem::path& dir, bool export_joint_trajectory = false,
                     double time_scale = 1) {
  if (!(time_scale >= 1 && time_scale <= planner::kMaxTimeScale))
    throw py::value_error("time_scale: must be a number from 1 to " +
                          std::to_string(static_cast<int>(planner::kMaxTimeScale)));
  std::string scenario_file;
  std::filesystem::create_directories(dir);
  if (p.scenario->file.empty()) {
    scenario_file = (dir / "scenario.yaml").string();
    io::write_file_atomically(scenario_file, p.scenario->text);
  }
  const std::lock_guard<std::mutex> lock(*p.scenario->task_mutex);
  p.scenario->task->restart();
  planner::PlanOptions o = p.options;
  o.export_joint_trajectory = export_joint_trajectory;
  o.time_scale = time_scale;
  return planner::write_plan(dir.string(), *p.scenario->task, p.result, o, scenario_file);
}

}  // namespace

py::dict verify_directory(const std::string& dir) {
  const planner::VerifyReport r = without_gil([&] { return planner::verify_plan(dir); });
  py::dict out = to_python(planner::verify_report_json(r));
  out["report"] = planner::format_verify_report(r);
  return out;
}

namespace {

// `cograsp verify` on the plan as written to a temporary directory (the check reads the files).
py::dict verify(Plan& p) {
  std::string pattern = (std::filesystem::temp_directory_path() / "cograsp-verify-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("verify: no temporary directory in " + pattern);
  const std::filesystem::path dir(pattern);
  try {
    write(p, dir);
    py::dict out = verify_directory(dir.string());
    std::filesystem::remove_all(dir);
    return out;
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
}

// The plan at times t [s] in [0, duration]: a scalar gives one sample, an array one per element.
py::dict sample(const Plan& p, py::handle t_in) {
  const bool scalar = py::module_::import("numpy").attr("ndim")(t_in).cast<int>() == 0;
  const std::vector<double> ts = doubles(t_in, "t [s]");
  const double T = p.result.profile.duration_s;
  std::vector<double> rows, sddd;
  for (double t : ts) {
    if (!(t >= 0 && t <= T))
      throw py::value_error("t = " + io::shortest_text(t) + " s: outside the plan, 0 to " + io::shortest_text(T) +
                            " s");
    const planner::ProfileSample x = planner::profile_at(p.result.profile, t);
    planner::append_trajectory_row(p.scenario->task->state_at(x.s), x, p.contacts(), rows);
    sddd.push_back(x.sdddot);
  }
  const planner::TrajectoryLayout layout = p.layout();
  const std::size_t width = layout.header().size();
  py::dict out;
  const char* scalars[] = {"t", "s", "sd", "sdd"};
  for (int c = 0; c < 4; ++c) out[scalars[c]] = columns(rows, width, c, 1, true);
  out["sddd"] = array(sddd, {static_cast<py::ssize_t>(sddd.size())});
  const char* blocks[] = {"q", "qd", "qdd", "qddd", "tau"};
  for (int b = 0; b < 5; ++b) out[blocks[b]] = joint_block(rows, layout, b);
  out["power"] = columns(rows, width, layout.power_column(), 1, true);
  out["f_N"] = contact_block(rows, layout, 0);
  out["f_T"] = contact_block(rows, layout, 1);
  if (!scalar) return out;
  py::dict one;
  for (auto item : out) one[item.first] = item.second.is_none() ? py::none() : item.second.attr("__getitem__")(0);
  return one;
}

using P = Plan;
using PlanClass = py::class_<P, std::shared_ptr<P>>;

// What the plan is: its durations, bounds, times and segments.
void def_plan_figures(PlanClass& c) {
  c.def_property_readonly("scenario", [](const P& p) { return p.scenario; })
      .def_property_readonly(
          "duration", [](const P& p) { return p.result.profile.duration_s; }, "t_e [s].")
      .def_property_readonly(
          "dp3_duration", [](const P& p) { return p.result.refine.dp3_duration_s; },
          "t_e of DP3's own profile before the refinement [s].")
      .def_property_readonly(
          "lower_bound",
          [](const P& p) -> py::object {
            return p.result.bound.feasible ? py::float_(p.result.bound.duration_s) : py::object(py::none());
          },
          "The second-order (no jerk limits) time-optimal duration [s], a lower bound; None if infeasible.")
      .def_property_readonly(
          "solve_time", [](const P& p) { return p.result.solve_time_s; },
          "Wall-clock time of DP3 and its refinement [s].")
      .def_property_readonly(
          "sample_time", [](const P& p) { return p.result.sample_time_s; },
          "Wall-clock time of sampling the constraint coefficients [s].")
      .def_property_readonly(
          "bound_time", [](const P& p) { return p.result.bound_time_s; },
          "Wall-clock time of the second-order bound [s].")
      .def_property_readonly(
          "period", [](const P& p) { return p.scenario->task->settings().period_s; },
          "The controller period of the samples [s].")
      .def_property_readonly("robots", &P::robots)
      .def_property_readonly("joint_names", &joint_names, "Columns of q, qd, ...: r<robot>_q<joint>.")
      .def_property_readonly(
          "segments", [](const P& p) { return to_python(planner::plan_segments(p.result.problem, p.result.profile)); },
          "Per segment of the profile: s and z range, shape, duration_s, the active constraint and its ratio.");
}

// The trajectory at the controller period, sampled once on first use.
void def_plan_arrays(PlanClass& c) {
  const auto table = [](P& p) -> const planner::TrajectoryTable& { return p.trajectory(); };
  c.def_property_readonly(
       "t", [=](P& p) { return columns(table(p).values, table(p).header.size(), 0, 1, true); },
       "Sample times [s], one per controller period, the last at rest.")
      .def_property_readonly(
          "s", [=](P& p) { return columns(table(p).values, table(p).header.size(), 1, 1, true); },
          "Path parameter s in [0, 1].")
      .def_property_readonly(
          "sd", [=](P& p) { return columns(table(p).values, table(p).header.size(), 2, 1, true); }, "ds/dt [1/s].")
      .def_property_readonly(
          "sdd", [=](P& p) { return columns(table(p).values, table(p).header.size(), 3, 1, true); }, "d²s/dt² [1/s²].")
      .def_property_readonly(
          "sddd",
          [](const P& p) {
            std::vector<double> v;
            for (const auto& x : p.samples) v.push_back(x.sdddot);
            return array(v, {static_cast<py::ssize_t>(v.size())});
          },
          "d³s/dt³ [1/s³].")
      .def_property_readonly(
          "q", [=](P& p) { return joint_block(table(p).values, table(p).layout, 0); },
          "Joint positions [rad], samples x joints·robots.")
      .def_property_readonly(
          "qd", [=](P& p) { return joint_block(table(p).values, table(p).layout, 1); }, "Joint velocities [rad/s].")
      .def_property_readonly(
          "qdd", [=](P& p) { return joint_block(table(p).values, table(p).layout, 2); },
          "Joint accelerations [rad/s²].")
      .def_property_readonly(
          "qddd", [=](P& p) { return joint_block(table(p).values, table(p).layout, 3); }, "Joint jerks [rad/s³].")
      .def_property_readonly(
          "tau", [=](P& p) { return joint_block(table(p).values, table(p).layout, 4); },
          "Joint (drive) torques [N m], with the object's share in a grasp.")
      .def_property_readonly(
          "power",
          [=](P& p) {
            return columns(table(p).values, table(p).header.size(), table(p).layout.power_column(), 1, true);
          },
          "Total drive power [W].")
      .def_property_readonly(
          "f_N", [=](P& p) { return contact_block(table(p).values, table(p).layout, 0); },
          "Contact normal forces [N], samples x robots (None without contacts).")
      .def_property_readonly(
          "f_T", [=](P& p) { return contact_block(table(p).values, table(p).layout, 1); },
          "Contact tangential force magnitudes [N], samples x robots (None without contacts).");
}

void bind_plan_class(py::module_& m) {
  PlanClass c(m, "Plan",
              "A time-optimal jerk-limited plan (DP3, refined): its duration, bounds and the trajectory at the "
              "controller period.");
  def_plan_figures(c);
  def_plan_arrays(c);
  c.def("sample", &sample, py::arg("t"),
        "The plan at time(s) t [s] in [0, duration]: a dict of t, s, sd, sdd, sddd, q, qd, qdd, qddd, tau, "
        "power, f_N, f_T (arrays over t, or single values for a scalar t).")
      .def(
          "_write_files",
          [](P& p, const std::filesystem::path& dir, bool export_joint_trajectory, double time_scale) {
            return to_python(write(p, dir, export_joint_trajectory, time_scale));
          },
          py::arg("dir"), py::arg("export_joint_trajectory") = false, py::arg("time_scale") = 1.0)
      .def("verify", &verify,
           "`cograsp verify` on this plan: every limit re-checked from the written trajectory, independently "
           "of the planner. A dict: passed, worst, uses (constraint, worst, at_t), report.")
      .def("__repr__", [](const P& p) {
        return "Plan('" + p.scenario->task->name() + "', duration " + io::shortest_text(p.result.profile.duration_s) +
               " s)";
      });
}

}  // namespace

void bind_plan(py::module_& m) {
  bind_plan_class(m);
  m.def(
      "plan",
      [](const std::shared_ptr<Scenario>& s, py::object grid, bool refine, int threads, double jerk_scale,
         double time_limit_s, bool progress, double smoothness) {
        return make(s, options(grid, refine, threads, jerk_scale, time_limit_s, progress, smoothness));
      },
      py::arg("scenario"), py::arg("grid") = py::none(), py::arg("refine") = true, py::arg("threads") = 2,
      py::arg("jerk_scale") = 1.0, py::arg("time_limit_s") = 3600.0, py::arg("progress") = false,
      py::arg("smoothness") = planner::PlanOptions{}.smoothness_weight,
      "`cograsp plan`: DP3 and its refinement for a scenario. grid (N_s, N_z, N_ch), default the scenario's; "
      "smoothness the refinement's price on the path jerk's variation (`--smoothness`); progress prints to "
      "stderr. Raises PlanInfeasible naming s and the constraint, ValueError for bad input.");
  m.def(
      "plan_joint_path",
      [](const Robot& robot, py::handle waypoints, py::handle v_max, py::handle a_max, py::handle j_max,
         py::handle tau_max, const std::string& interpolation, py::object grid, double period, py::handle power,
         py::handle gravity, bool refine, int threads, double time_limit_s, bool progress) {
        JointPathArguments a{robot,         waypoints, v_max,  a_max, j_max,  tau_max,
                             interpolation, grid,      period, power, gravity};
        const std::shared_ptr<Scenario> s = joint_path_scenario(a);
        return make(s, options(py::none(), refine, threads, 1.0, time_limit_s, progress));
      },
      py::arg("robot"), py::arg("waypoints"), py::arg("v_max"), py::arg("a_max"), py::arg("j_max"),
      py::arg("tau_max") = py::none(), py::arg("interpolation") = "linear", py::arg("grid") = py::none(),
      py::arg("period") = 400e-6, py::arg("power_W") = py::none(), py::arg("gravity_m_s2") = py::none(),
      py::arg("refine") = true, py::arg("threads") = 2, py::arg("time_limit_s") = 3600.0, py::arg("progress") = false,
      "Time-optimal jerk-limited motion of one robot (1 to 7 joints) along a joint path through `waypoints` "
      "[rad] (K x joints; linear: exactly two). Limits per joint or one for all: v_max [rad/s], a_max [rad/s²], j_max "
      "[rad/s³], tau_max [N m] (None: torque unlimited); interpolation linear or quintic_spline; grid (N_s, N_z, "
      "N_ch); period [s] of the samples; power_W (min, max) [W]. Raises ValueError naming the argument, "
      "PlanInfeasible naming s and the constraint.");
}

}  // namespace cograsp::python
