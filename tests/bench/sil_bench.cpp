// The SIL bench's speed: one whole run of the moderate paper plan (press, follow, 0.3 s hold) on the
// ideal and the realistic plant, as simulated seconds per wall-clock second (issue 23's target: 10).
// The plan and its table are made once at start into a temporary directory, or taken from
// COGRASP_PLAN_DIR.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "sim/bench/sil_bench.hpp"
#include "tables/compiler/table_compiler.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::test {
namespace {

const planner::PlanDirectory& plan() {
  static const planner::PlanDirectory p = [] {
    std::string dir = std::getenv("COGRASP_PLAN_DIR") ? std::getenv("COGRASP_PLAN_DIR") : "";
    if (dir.empty()) {
      dir = (std::filesystem::temp_directory_path() / "cograsp_sil_bench").string();
      auto task = planner::load_plan_task(source_path("examples/paper_moderate.yaml"));
      planner::PlanOptions o;
      const planner::PlanResult r = planner::make_plan(*task, o);
      planner::write_plan(dir, *task, r, o);
      tables::compile_plan_directory(dir, {}, nullptr);
    }
    return planner::read_plan_directory(dir);
  }();
  return p;
}

void BM_SilRun(benchmark::State& st, scenario::PlantModel model) {
  sim::SilOptions o;
  o.plant = model;
  double simulated = 0, wall = 0;
  long steps = 0;
  for (auto _ : st) {
    const sim::SilResult r = sim::run_sil(plan(), o);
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
