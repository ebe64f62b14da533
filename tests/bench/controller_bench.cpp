// One full controller cycle for both robots (sensors in, supervisor, table interpolation, admittance
// and position loops, drive commands out) on the host, fixed point and double, while following the
// moderate paper plan. The plan and its table are made once at start (DP3, about a second) into a
// temporary directory, or taken from COGRASP_PLAN_DIR.
#include <benchmark/benchmark.h>

#include <type_traits>
#include <vector>

#include "tests/support/bench_plan.hpp"
#include "tests/support/control_replay.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::test {
namespace {

const ControlReplay& replay() {
  static const ControlReplay r(bench_plan_dir("cograsp_controller_bench"));
  return r;
}

// The inputs of a fixed-point run from boot: warm_up cycles up to following, then 400 following.
struct Recording {
  std::vector<control::FixedCycleInputs> warm_up, follow;
};

Recording record(const ControlReplay& r) {
  control::FixedController c(r.fixed_config, *r.interpolator);
  c.boot(r.table_status);
  control::FixedCycleOutputs out{};
  Recording rec;
  while (c.mode() != control::Mode::follow && rec.warm_up.size() < 100000) {
    rec.warm_up.push_back(r.inputs(c));
    c.step(rec.warm_up.back(), out);
  }
  for (int n = 0; n < 400; ++n) {
    rec.follow.push_back(r.inputs(c));
    c.step(rec.follow.back(), out);
  }
  return rec;
}

template <class Controller, class Convert>
void BM_Cycle(benchmark::State& st, Controller& c, const Recording& rec, Convert convert) {
  using Inputs = decltype(convert(rec.warm_up[0]));
  typename std::remove_reference_t<decltype(c)>::Outputs out{};
  for (const auto& in : rec.warm_up) c.step(convert(in), out);
  if (c.mode() != control::Mode::follow) st.SkipWithError("the controller is not following");
  std::vector<Inputs> inputs;
  for (const auto& in : rec.follow) inputs.push_back(convert(in));
  std::size_t i = 0;
  for (auto _ : st) {
    c.step(inputs[i], out);
    benchmark::DoNotOptimize(out);
    i = i + 1 == inputs.size() ? 0 : i + 1;
  }
}

void BM_CycleFixed(benchmark::State& st) {
  const ControlReplay& r = replay();
  static const Recording rec = record(r);
  control::FixedController c(r.fixed_config, *r.interpolator);
  c.boot(r.table_status);
  BM_Cycle(st, c, rec, [](const control::FixedCycleInputs& in) { return in; });
}
BENCHMARK(BM_CycleFixed);

void BM_CycleDouble(benchmark::State& st) {
  const ControlReplay& r = replay();
  static const Recording rec = record(r);
  DoubleController c(r.double_config, *r.double_references);
  c.boot(r.table_status);
  BM_Cycle(st, c, rec, [](const control::FixedCycleInputs& in) { return to_double(in); });
}
BENCHMARK(BM_CycleDouble);

}  // namespace
}  // namespace cograsp::test

BENCHMARK_MAIN();
