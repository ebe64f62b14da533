// The SIL bench's speed: one whole run of the moderate paper plan (press, follow, 0.3 s hold) on the
// ideal and the realistic plant, as simulated seconds per wall-clock second (issue 23's target: 10).
// The plan and its table are made once at start into a temporary directory, or taken from
// COGRASP_PLAN_DIR.
#include <benchmark/benchmark.h>

#include "planner_host/planner/plan_dir.hpp"
#include "sim/bench/sil_bench.hpp"
#include "tests/support/bench_plan.hpp"

namespace cograsp::test {
namespace {

const planner::PlanDirectory& plan() {
  static const planner::PlanDirectory p = planner::read_plan_directory(bench_plan_dir("cograsp_sil_bench"));
  return p;
}

void BM_SilRun(benchmark::State& st, scenario::PlantModel model) {
  const planner::PlanDirectory& p = plan();  // made before the timing starts
  sim::SilOptions o;
  o.plant = model;
  double simulated = 0, wall = 0;
  long steps = 0;
  for (auto _ : st) {
    const sim::SilResult r = sim::run_sil(p, o);
    simulated += r.summary.at("simulated_s").get<double>();
    wall += r.summary.at("wall_s").get<double>();
    steps = r.summary.at("integrator_steps").get<long>();
    benchmark::DoNotOptimize(r.samples.data());
  }
  st.counters["realtime_factor"] = simulated / wall;
  st.counters["integrator_steps"] = static_cast<double>(steps);
}

BENCHMARK_CAPTURE(BM_SilRun, ideal_plant, scenario::PlantModel::ideal)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SilRun, realistic_plant, scenario::PlantModel::realistic)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cograsp::test

BENCHMARK_MAIN();
