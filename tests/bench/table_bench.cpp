// The table's cost in the controller: one interpolation of both robots' references (every signal,
// every output order) per 400 µs cycle, in fixed point on the host; and opening (checking) a table
// of the paper's size once at boot.
#include <benchmark/benchmark.h>

#include "tables/compiler/table_builder.hpp"
#include "tables/compiler/table_compiler.hpp"
#include "tables/reader/table_interpolator.hpp"
#include "tests/support/synthetic_plan.hpp"

namespace cograsp::tables {
namespace {

std::vector<std::uint8_t> table(std::uint32_t spacing, int extra, double duration_s) {
  PlanSignals s = test::synthetic_signals(2, true, duration_s);
  const TableLayout l = uniform_layout(s.plan_samples, spacing, extra);
  s.extend_at_rest(std::size_t{l.knots.back()} + 1);
  return build_table(s, l, {1, 2});
}

// Arguments: knot spacing, extra orders.
void BM_InterpolateBothRobots(benchmark::State& st) {
  const auto t = table(static_cast<std::uint32_t>(st.range(0)), static_cast<int>(st.range(1)), 0.4);
  TableView v;
  if (v.open(t.data(), t.size(), {2, true, 400, 1}) != TableError::ok) st.SkipWithError("table refused");
  const TableInterpolator interp(v);
  RobotReference ref[2];
  std::uint32_t i = 0;
  for (auto _ : st) {
    interp.at(i, ref);
    benchmark::DoNotOptimize(ref);
    i = (i + 7) % v.header().sample_count;
  }
}
BENCHMARK(BM_InterpolateBothRobots)->Args({1, 0})->Args({2, 1})->Args({32, 1});

void BM_OpenPaperSizedTable(benchmark::State& st) {
  const auto t = table(1, 0, 0.3684);  // the moderate plan: 922 samples, 321 kB
  for (auto _ : st) {
    TableView v;
    benchmark::DoNotOptimize(v.open(t.data(), t.size(), {2, true, 400, 1}));
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * t.size()));
}
BENCHMARK(BM_OpenPaperSizedTable)->Unit(benchmark::kMicrosecond);

// The compiler's choice of knots and its check on a smooth 0.4 s motion of two robots (1,001 samples).
void BM_CompileSmoothMotion(benchmark::State& st) {
  const PlanSignals s = test::synthetic_signals(2, true, 0.4);
  std::size_t knots = 0;
  for (auto _ : st) knots = compile_table(s, {1, 2}, Tolerances{}).layout.knots.size();
  st.counters["knots"] = static_cast<double>(knots);
}
BENCHMARK(BM_CompileSmoothMotion)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cograsp::tables

BENCHMARK_MAIN();
