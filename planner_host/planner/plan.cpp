#include "planner_host/planner/plan.hpp"
#include "planner_host/io/finite_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/planner/joint_trajectory_export.hpp"
#include "planner_host/planner/plan_admittance.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/plan_grasp_force.hpp"
#include "planner_host/planner/smoothness.hpp"

namespace cograsp::planner {
namespace {

constexpr std::size_t kPlanMemoryBytes = std::size_t{4} << 30;
constexpr double kMaxTrajectorySamples = 1e7;  // trajectory.csv of about 4 GB

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Refuses a grid whose problem and DP3 nodes would not fit in kPlanMemoryBytes, with the figure.
// `N_z_along`: N_z was taken along with an N_s given alone (grid_used), which the message says.
void require_grid_fits(int N_s, int N_ch, const Dp3Options& d, bool N_z_along) {
  const std::size_t samples = static_cast<std::size_t>(N_s - 1) * static_cast<std::size_t>(N_ch) + 1;
  const std::size_t bytes = samples * sizeof(Sample) + dp3_grid_bytes(N_s, d);
  if (bytes > kPlanMemoryBytes) {
    char m[260];
    std::snprintf(m, sizeof m, "the grid N_s %d, N_z %d, N_ch %d needs about %.1f GB, more than the %.0f GB allowed%s",
                  N_s, d.N_z, N_ch, bytes * 1e-9, kPlanMemoryBytes * 1e-9,
                  N_z_along ? " (N_z grew with N_s in the scenario's proportion: give --N_z to choose it)" : "");
    throw std::invalid_argument(m);
  }
}

// DP3's finding; where every limit holds at some speed, also whether a motion without jerk limits
// exists on the same checkpoints (the second-order reachability): then a finer grid or larger jerk
// limits may find one, else neither will.
std::string infeasibility_message(const Problem& problem, const Infeasible& dp3) {
  char b[240];
  std::snprintf(b, sizeof b, "no feasible motion: at s = %.4g, ", dp3.s);
  std::string m = b + dp3.reason;
  if (!dp3.limits_hold_at_a_speed) return m;
  const SecondOrderResult bound = solve_second_order(problem);
  if (bound.feasible) {
    std::snprintf(b, sizeof b,
                  ": a finer grid (N_s, N_z) or larger jerk limits may find one (without jerk limits a motion "
                  "of %.4g s exists)",
                  bound.duration_s);
  } else if (bound.cannot_come_to_rest) {
    std::snprintf(b, sizeof b,
                  ", and none exists without jerk limits either: from s = %.4g no speed can still come to rest "
                  "by s = 1 (so no finer grid will find one: the path or its limits must change)",
                  bound.infeasible_s);
  } else {
    std::snprintf(b, sizeof b,
                  ", and none exists without jerk limits either: it comes to rest at s = %.4g and cannot go on (so "
                  "no finer grid will find one: the path or its limits must change)",
                  bound.infeasible_s);
  }
  return m + b;
}

}  // namespace

GridUsed grid_used(const scenario::PlannerSettings& st, const PlanOptions& o) {
  const int N_s = o.N_s ? o.N_s : st.N_s;
  const auto scaled = static_cast<int>(std::lround(static_cast<double>(st.N_z) * N_s / st.N_s));
  const int N_z = o.N_z ? o.N_z : std::clamp(scaled, scenario::kGrid.N_z_min, scenario::kGrid.N_z_max);
  return {N_s, N_z, o.N_ch ? o.N_ch : st.N_ch};
}

PlanResult make_plan(PlanTask& task, const PlanOptions& o) {
  if (!(o.smoothness_weight >= 0 && std::isfinite(o.smoothness_weight)))
    throw std::invalid_argument("make_plan: the smoothness weight must be a finite number >= 0, not " +
                                std::to_string(o.smoothness_weight));
  const auto [N_s, N_z, N_ch] = grid_used(task.settings(), o);
  Dp3Options d;
  d.N_z = N_z;
  d.threads = o.threads;
  require_grid_fits(N_s, N_ch, d, o.N_s != 0 && o.N_z == 0);
  PlanResult r;
  auto t0 = std::chrono::steady_clock::now();
  if (o.progress)
    o.progress("sampling the constraint coefficients at " + std::to_string((N_s - 1) * N_ch + 1) + " points");
  r.problem = task.problem(N_s, N_ch);
  for (auto& l : r.problem.limits) l.jerk *= o.jerk_scale;
  r.sample_time_s = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  int last = -1;
  d.progress = [&, t0](int stage, int stages) {
    if (seconds_since(t0) > o.time_limit_s) {
      char m[160];
      std::snprintf(m, sizeof m, "--time-limit: %.6g s reached at DP3 stage %d/%d (a smaller grid, or more time)",
                    o.time_limit_s, stage, stages);
      throw io::InputError(m);
    }
    const int pct = 100 * stage / stages;
    if (o.progress && pct / 10 != last / 10)
      o.progress("DP3: stage " + std::to_string(stage) + "/" + std::to_string(stages));
    last = pct;
  };
  const Dp3Result dp = solve_dp3(r.problem, d);
  r.transitions = dp.transitions_checked;
  if (!dp.profile) throw Infeasibility(infeasibility_message(r.problem, dp.infeasible));
  r.profile = r.dp3_profile = *dp.profile;
  r.refine.dp3_duration_s = r.refine.duration_s = r.profile.duration_s;
  if (o.refine) {
    if (o.progress) o.progress("refining DP3's profile");
    RefineOptions ro;
    ro.smoothness_weight = o.smoothness_weight;
    ro.progress = [&, t0](int iteration, double duration_s) {
      if (seconds_since(t0) > o.time_limit_s) {
        char m[200];
        std::snprintf(m, sizeof m,
                      "--time-limit: %.6g s reached in the refinement after DP3, iteration %d (a smaller grid, "
                      "--no-refine, or more time)",
                      o.time_limit_s, iteration);
        throw io::InputError(m);
      }
      if (o.progress) {
        char m[80];
        std::snprintf(m, sizeof m, "refinement: iteration %d, t_e %.4f s", iteration, duration_s);
        o.progress(m);
      }
    };
    r.profile = refine_profile(r.problem, *dp.profile, ro, &r.refine);
  }
  r.solve_time_s = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  if (o.progress) o.progress("second-order bound (no jerk limits)");
  r.bound = solve_second_order(r.problem);
  r.bound_time_s = seconds_since(t0);
  return r;
}

nlohmann::json plan_segments(const Problem& p, const SpeedProfile& profile) {
  const double h = p.h();
  nlohmann::json segments = nlohmann::json::array();
  for (std::size_t k = 0; k < profile.segments.size(); ++k) {
    const Segment& seg = profile.segments[k];
    const double s0 = profile.segment_start[k];
    const int first = static_cast<int>(std::lround(s0 / h * p.N_ch));
    const int count = static_cast<int>(std::lround(seg.length() / h * p.N_ch));
    Ratio worst{-1, Kind::velocity, 0};
    for (int c = 1; c <= count; ++c) {
      const ZState z = seg.at(c * h / p.N_ch);
      const Ratio w = p.worst(p.samples[first + c], z.z, z.dz, z.ddz, std::isfinite(z.ddz));
      if (w.value > worst.value) worst = w;
    }
    const char* shape =
        seg.shape() == Segment::Shape::start ? "start" : (seg.shape() == Segment::Shape::stop ? "stop" : "cubic");
    segments.push_back({{"s", {s0, s0 + seg.length()}},
                        {"z", {seg.at(0).z, seg.end().z}},
                        {"shape", shape},
                        {"duration_s", seg.duration()},
                        {"active", p.describe(worst)},
                        {"ratio", worst.value}});
  }
  return segments;
}

namespace {

// How close the motion runs to its limits, over the samples where it moves (rest is at the grasp's
// own limits): the smallest largest use of a limit, and the share of samples above 0.9.
struct Closeness {
  double min_active = INFINITY, above_90 = 0;
};

// trajectory.csv: one row per controller sample, the joints' motion and torques, the power and the
// contact forces; written atomically.
Closeness write_trajectory(const std::string& dir, PlanTask& task, const Problem& p,
                           const std::vector<ProfileSample>& samples, bool export_joint_trajectory,
                           nlohmann::json& grasp_force, nlohmann::json& admittance) {
  Closeness close;
  const TrajectoryTable table = sample_trajectory(task, samples, [&](const Sample& c, const ProfileSample& x) {
    if (x.z <= 0) return;
    const double rz = std::sqrt(x.z);
    const double w = p.worst(c, x.z, x.dz, 2 * x.sdddot / rz, true).value;
    close.min_active = std::min(close.min_active, w);
    close.above_90 += (w >= 0.9);
  });
  if (const task::TaskModel* model = task.task_model()) {
    const ColumnSource column = [&](const std::string& name) {
      const std::size_t c =
          static_cast<std::size_t>(std::find(table.header.begin(), table.header.end(), name) - table.header.begin());
      std::vector<double> v(table.samples());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = table.values[i * table.header.size() + c];
      return v;
    };
    // The admittance first (the scenario's, or chosen for this plan), then the grasp force it makes.
    auto start = std::chrono::steady_clock::now();
    scenario::AdmittanceSettings used = model->scenario().admittance;
    if (used.automatic) {
      const task::AdmittanceChoice choice = plan_admittance(*model, column);
      used = choice.admittance;
      admittance = admittance_json(used, &choice, seconds_since(start));
    } else {
      admittance = admittance_json(used, nullptr, 0.0);
    }
    start = std::chrono::steady_clock::now();
    const task::GraspForceProfile g = plan_grasp_force(*model, used, task.settings().period_s, column);
    grasp_force = grasp_force_json(g, seconds_since(start));
  }
  io::write_file_atomically(dir + "/trajectory.csv", trajectory_csv(table));
  if (export_joint_trajectory)
    io::write_file_atomically(dir + "/trajectory.json",
                              io::finite_dump(joint_trajectories(task, table), dir + "/trajectory.json"));
  return close;
}

nlohmann::json limits_json(const Problem& p) {
  nlohmann::json limits = nlohmann::json::array();
  for (const JointLimit& l : p.limits) {
    limits.push_back({{"robot", l.robot},
                      {"joint", l.joint},
                      {"velocity_rad_s", l.velocity},
                      {"acceleration_rad_s2", l.acceleration},
                      {"jerk_rad_s3", l.jerk},
                      {"torque_speed_rad_s", l.torque.speed()},
                      {"torque_N_m", l.torque.torque()}});
  }
  return {{"joints", limits},
          {"power_W", p.has_power ? nlohmann::json({p.power_min, p.power_max}) : nlohmann::json(nullptr)},
          {"normal_force_N", p.n_contacts ? nlohmann::json({p.normal_min, p.normal_max}) : nlohmann::json(nullptr)}};
}

}  // namespace

nlohmann::json write_plan(const std::string& dir, PlanTask& task, const PlanResult& r, const PlanOptions& o,
                          const std::string& scenario_file) {
  if (!(o.time_scale >= 1))
    throw std::invalid_argument("write_plan: time_scale must be at least 1, not " + std::to_string(o.time_scale));
  std::filesystem::create_directories(dir);
  const Problem& p = r.problem;
  const double period = task.settings().period_s;
  const nlohmann::json segments = plan_segments(p, r.profile);
  const double duration = o.time_scale * r.profile.duration_s;
  const double count = std::ceil(duration / period);
  if (!(count <= kMaxTrajectorySamples)) {
    char m[240];
    std::snprintf(m, sizeof m,
                  "the motion would take %.6g s, %.3g samples of %.6g s, more than %.0e: a velocity, acceleration or "
                  "jerk limit is far too small for this path",
                  duration, count, period, kMaxTrajectorySamples);
    throw io::input_error(task.scenario_file(), 0, "", m);
  }
  const std::vector<ProfileSample> samples = sample_profile_slowed(r.profile, period, o.time_scale);
  nlohmann::json grasp_force, admittance;
  const Closeness close = write_trajectory(dir, task, p, samples, o.export_joint_trajectory, grasp_force, admittance);
  nlohmann::json plan;
  plan["scenario"] = task.name();
  plan["scenario_file"] =
      std::filesystem::absolute(scenario_file.empty() ? task.scenario_file() : scenario_file).string();
  plan["duration_s"] = duration;
  plan["time_scale"] = o.time_scale;  // duration_s is the slowed motion's; the others are the optimum's
  plan["smoothness_weight"] = o.smoothness_weight;
  plan["dp3_duration_s"] = r.refine.dp3_duration_s;
  plan["refinement"] = {{"iterations", r.refine.iterations},
                        {"steps_taken", r.refine.steps_taken},
                        {"stop_raises", r.refine.stop_raises},
                        {"start_moves", r.refine.start_moves},
                        {"start_phased", r.refine.start_phased},
                        {"largest_lp_rows", r.refine.lp_rows_max},
                        {"time_s", r.refine.time_s},
                        {"dp3_ddz_variation", r.refine.dp3_ddz_variation},
                        {"ddz_variation", r.refine.ddz_variation}};
  plan["lower_bound_s"] = r.bound.feasible ? nlohmann::json(r.bound.duration_s) : nlohmann::json(nullptr);
  plan["jerk_price_percent"] = r.bound.feasible ? 100 * (r.profile.duration_s / r.bound.duration_s - 1) : 0.0;
  plan["grid"] = {{"N_s", p.N_s}, {"N_z", grid_used(task.settings(), o).N_z}, {"N_ch", p.N_ch}};
  plan["period_s"] = period;
  plan["samples"] = samples.size();
  plan["solve_time_s"] = r.solve_time_s;
  plan["sample_time_s"] = r.sample_time_s;
  plan["bound_time_s"] = r.bound_time_s;
  plan["transitions_checked"] = r.transitions;
  plan["jerk_scale"] = o.jerk_scale;
  plan["closest_to_limits"] = {
      {"min_over_time_of_largest_ratio", close.min_active},
      {"fraction_of_time_above_0.9", samples.size() > 1 ? close.above_90 / (samples.size() - 2) : 0.0}};
  const auto smoothness = [&](const SpeedProfile& prof) {
    const Smoothness m = measure_smoothness(task, p, sample_profile(prof, period));
    return nlohmann::json{{"jerk_variation_rad_s3", m.jerk_variation_rad_s3},
                          {"jerk_variation_in_limits", m.jerk_variation_in_limits},
                          {"path_jerk_sign_changes", m.path_jerk_sign_changes}};
  };
  plan["smoothness"] = {{"dp3", smoothness(r.dp3_profile)}, {"plan", smoothness(r.profile)}};
  if (!admittance.is_null()) plan["admittance"] = admittance;
  if (!grasp_force.is_null()) plan["grasp_force"] = grasp_force;
  plan["limits"] = limits_json(p);
  plan["segments"] = segments;
  io::write_file_atomically(dir + "/plan.json", io::finite_dump(plan, dir + "/plan.json"));
  return plan;
}

}  // namespace cograsp::planner
