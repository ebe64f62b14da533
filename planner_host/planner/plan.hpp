// `cograsp plan`: DP3 and the second-order bound for a scenario, and the plan directory
// (plan.json, trajectory.csv at the controller period), written to temporary names first.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "planner_host/planner/dp3.hpp"
#include "planner_host/planner/plan_task.hpp"
#include "planner_host/planner/reachability.hpp"
#include "planner_host/planner/refine.hpp"
#include "planner_host/planner/sampled_trajectory.hpp"

namespace cograsp::planner {

// No feasible motion: names the s and the constraint (exit code 3 in the CLI).
class Infeasibility : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlanResult {
  Problem problem;
  SpeedProfile profile;  // refined (or DP3's own with PlanOptions::refine off)
  SpeedProfile dp3_profile;
  RefineReport refine;
  SecondOrderResult bound;
  double sample_time_s = 0;  // building the problem (coefficients at every checkpoint)
  double solve_time_s = 0;   // DP3 and the refinement
  double bound_time_s = 0;
  long transitions = 0;
};

// The largest slow-down (time_scale) and smoothness price the CLI and Python take.
inline constexpr double kMaxTimeScale = 100, kMaxSmoothnessWeight = 100;

struct PlanOptions {
  int N_s = 0, N_z = 0, N_ch = 0;  // 0: the scenario's (N_z: see grid_used)
  int threads = 2;
  double jerk_scale = 1;  // multiplies every jerk limit (1e3: effectively none)
  double time_scale = 1;  // write_plan slows the optimal motion down this many times (>= 1)
  bool refine = true;     // the refinement after DP3 (refine.hpp)
  // The refinement's price on the variation of the path jerk (RefineOptions::smoothness_weight):
  // what removing all of DP3's may cost, as a fraction of t_e; the plan is never slower than DP3's.
  double smoothness_weight = 1e-3;
  double time_limit_s = 3600;  // wall clock for DP3 and the refinement: beyond it io::InputError names --time-limit
  bool export_joint_trajectory = false;  // write_plan also writes trajectory.json (joint_trajectory_export.hpp)
  std::function<void(const std::string&)> progress;
};

// The grid a plan is made on: each of N_s, N_z, N_ch as the options give it, else the scenario's;
// an N_s given without N_z takes N_z along in the scenario's proportion (the paper's 102 × 1020:
// N_z = 10 N_s), so that a finer path grid also gets finer steps of z and t_e converges.
struct GridUsed {
  int N_s, N_z, N_ch;
};
GridUsed grid_used(const scenario::PlannerSettings& settings, const PlanOptions& options);

PlanResult make_plan(PlanTask& task, const PlanOptions& options);

// The active constraint of every segment: its s and z range, shape, duration, the largest use of a
// limit at its checkpoints and which limit that is (plan.json's "segments").
nlohmann::json plan_segments(const Problem& problem, const SpeedProfile& profile);

// plan.json and trajectory.csv (and trajectory.json when asked) into dir (created if missing);
// returns plan.json's content.
// `scenario_file` is where the tools that read the plan find its scenario (default: the task's).
nlohmann::json write_plan(const std::string& dir, PlanTask& task, const PlanResult& result, const PlanOptions& options,
                          const std::string& scenario_file = {});

}  // namespace cograsp::planner
