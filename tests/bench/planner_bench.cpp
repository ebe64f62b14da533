// DP3 solve time on the paper's scenario and how it grows with N_s and N_z (the problem, i.e. the
// coefficients at every checkpoint, is built once per N_s outside the timing), alone and with the
// refinement after it.
// Target (issue 5): N_s = 102, N_z = 1020, N_ch = 10 with every constraint of both robots in <= 1 s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "planner_host/planner/cubic_fan.hpp"
#include "planner_host/planner/dp3.hpp"
#include "planner_host/planner/freed_memory.hpp"
#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_admittance.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/plan_grasp_force.hpp"
#include "planner_host/planner/plan_task.hpp"
#include "planner_host/planner/refine.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::planner {
namespace {

const Problem& problem(const std::string& name, int N_s) {
  static std::map<std::pair<std::string, int>, Problem> cache;
  auto key = std::make_pair(name, N_s);
  if (!cache.count(key)) {
    auto task = load_plan_task(test::source_path("examples/" + name + ".yaml"));
    cache[key] = task->problem(N_s, 10);
  }
  return cache[key];
}

void BM_Dp3(benchmark::State& state, const std::string& name) {
  const Problem& p = problem(name, static_cast<int>(state.range(0)));
  Dp3Options o;
  o.N_z = static_cast<int>(state.range(1));
  double te = 0;
  for (auto _ : state) {
    const Dp3Result r = solve_dp3(p, o);
    te = r.profile ? r.profile->duration_s : -1;
    state.counters["transitions"] = static_cast<double>(r.transitions_checked);
  }
  state.counters["t_e_s"] = te;
}

// DP3 and the refinement after it (planner/refine.hpp), as `cograsp plan` runs them.
void BM_Dp3AndRefine(benchmark::State& state, const std::string& name) {
  const Problem& p = problem(name, static_cast<int>(state.range(0)));
  Dp3Options o;
  o.N_z = static_cast<int>(state.range(1));
  double te = 0, te_dp3 = 0, refine_s = 0;
  for (auto _ : state) {
    const Dp3Result r = solve_dp3(p, o);
    if (!r.profile) continue;
    RefineReport rep;
    te = refine_profile(p, *r.profile, RefineOptions{}, &rep).duration_s;
    te_dp3 = r.profile->duration_s, refine_s = rep.time_s;
  }
  state.counters["t_e_s"] = te;
  state.counters["dp3_t_e_s"] = te_dp3;
  state.counters["refine_s"] = refine_s;
}

void grid(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Iterations(1);
  for (int Ns : {52, 102, 202}) b->Args({Ns, 1020});
  for (int Nz : {510, 2040}) b->Args({102, Nz});
}

// One check of every constraint of both robots at one checkpoint (DP3 spends most of its time
// here: about ten per transition).
void BM_FeasibleAtACheckpoint(benchmark::State& state) {
  const Problem& p = problem("paper_fast", 102);
  const Sample& x = p.samples[p.samples.size() / 2];
  double z = 0.5 * p.z_velocity_limit(x);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.feasible(x, z, 0.1, 0.2, true));
    z *= 1 + 1e-12;
  }
}
BENCHMARK(BM_FeasibleAtACheckpoint);

// The same verdict through DP3's cubic fan: one end value, all N_ch checkpoints of an interval (the
// fan aimed once at a state near the second-order optimum; the end values sweep the jerk window).
constexpr int kFanStage = 50;  // mid-path
double half_velocity_limit(const Problem& p) {
  return 0.5 * p.z_velocity_limit(p.sample(kFanStage, 0));
}

void BM_CubicFanEndValue(benchmark::State& state) {
  const Problem& p = problem("paper_fast", 102);
  CubicFan fan(p, true);
  const double z = half_velocity_limit(p);
  fan.aim(kFanStage, {z, 0.0, 0.0});
  double z_end = z * (1 - 1e-3);
  long feasible = 0;
  for (auto _ : state) {
    feasible += fan.feasible(z_end);
    z_end = z_end < z * (1 + 1e-3) ? z_end + 1e-6 * z : z * (1 - 1e-3);
  }
  state.counters["feasible_share"] = static_cast<double>(feasible) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CubicFanEndValue);

// Aiming the fan at one state: what DP3 pays once per node.
void BM_CubicFanAim(benchmark::State& state) {
  const Problem& p = problem("paper_fast", 102);
  CubicFan fan(p, true);
  const double z = half_velocity_limit(p);
  double dz = 0;
  for (auto _ : state) {
    fan.aim(kFanStage, {z, dz, 0}, {0.99 * z, 1.01 * z});
    dz += 1e-9;
  }
}
BENCHMARK(BM_CubicFanAim);

// An example's plan written to a temporary directory and read back, as `table compile` and `sil`
// read it; removed again with the object.
struct WrittenPlan {
  static PlanDirectory plan_and_read(const std::string& dir, const std::string& name) {
    auto task = load_plan_task(test::source_path("examples/" + name + ".yaml"));
    const PlanOptions o;
    write_plan(dir, *task, make_plan(*task, o), o);
    return read_plan_directory(dir);
  }
  explicit WrittenPlan(const std::string& name)
      : dir(test::scratch_path("cograsp_bench_" + name).string()), plan(plan_and_read(dir, name)), scenario(plan) {}
  ~WrittenPlan() { std::filesystem::remove_all(dir); }
  std::string dir;
  PlanDirectory plan;
  PlanScenario scenario;
};

// The grasp-force profile of a paper plan (issue 20: target 10 ms): from the trajectory's columns to
// f_I*, f_N* and Δx of both contacts, the task inertia at every sample included, as `plan`,
// `table compile` and `sil` compute it.
void BM_GraspForceProfile(benchmark::State& state, const std::string& name) {
  const WrittenPlan written(name);
  const PlanDirectory& plan = written.plan;
  const PlanScenario& scenario = written.scenario;
  double blend = 0;
  for (auto _ : state) {
    const task::GraspForceProfile g =
        plan_grasp_force(*scenario.task_model(), scenario.grasp()->admittance, plan.period_s,
                         [&](const std::string& c) { return plan.trajectory.column(c); });
    blend = g.blend;
  }
  state.counters["samples"] = static_cast<double>(plan.trajectory.samples());
  state.counters["blend"] = blend;
}
BENCHMARK_CAPTURE(BM_GraspForceProfile, paper_moderate, std::string("paper_moderate"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GraspForceProfile, paper_fast, std::string("paper_fast"))->Unit(benchmark::kMillisecond);

// `admittance: auto`'s choice of the normal axis on a paper plan (issue 20, item 4): 18 contact
// loops discretised, then the candidate masses tried until one keeps the gears' ringing damped.
void BM_AdmittanceChoice(benchmark::State& state, const std::string& name) {
  const WrittenPlan written(name);
  const PlanDirectory& plan = written.plan;
  const PlanScenario& scenario = written.scenario;
  double k_M = 0, tried = 0;
  for (auto _ : state) {
    const task::AdmittanceChoice c = plan_admittance(
        *scenario.task_model(), [&](const std::string& column) { return plan.trajectory.column(column); });
    k_M = c.admittance.k_M[0], tried = c.candidates_tried;
  }
  state.counters["k_M1"] = k_M;
  state.counters["candidates"] = tried;
}
BENCHMARK_CAPTURE(BM_AdmittanceChoice, paper_moderate, std::string("paper_moderate"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AdmittanceChoice, paper_fast, std::string("paper_fast"))->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_Dp3, paper_moderate, std::string("paper_moderate"))->Apply(grid);
BENCHMARK_CAPTURE(BM_Dp3, paper_fast, std::string("paper_fast"))->Apply(grid);
BENCHMARK_CAPTURE(BM_Dp3AndRefine, paper_moderate, std::string("paper_moderate"))->Apply(grid);
BENCHMARK_CAPTURE(BM_Dp3AndRefine, paper_fast, std::string("paper_fast"))->Apply(grid);

}  // namespace
}  // namespace cograsp::planner

int main(int argc, char** argv) {
  cograsp::planner::keep_freed_memory();  // as the CLI and the Python module do
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
