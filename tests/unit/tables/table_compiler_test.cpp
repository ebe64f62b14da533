// The compiler's choice of knots, on closed-form signals: where the motion is smooth the knots spread
// to long gaps, where a jerk jumps they sit on both sides of the jump; the firmware's own
// interpolation of what it chose meets every tolerance (recomputed here by the reader), `--max-gap 1`
// gives a knot at every sample, and tolerances no layout can meet are refused, naming the closest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tables/compiler/table_compiler.hpp"
#include "tests/support/synthetic_plan.hpp"

namespace cograsp::tables {
namespace {

constexpr std::uint64_t kModel = 0x0123456789ABCDEFull;

std::uint32_t largest_gap_near(const TableLayout& l, std::uint32_t sample, std::uint32_t radius) {
  std::uint32_t g = 0;
  for (std::size_t k = 1; k < l.knots.size(); ++k)
    if (l.knots[k] + radius >= sample && l.knots[k - 1] <= sample + radius)
      g = std::max(g, l.knots[k] - l.knots[k - 1]);
  return g;
}

// Joint 1 of robot 1 gets a jerk pulse of ±J from sample `at` on (+J for d samples, −J for 2d, +J
// for d: at rest again after it), integrated exactly from sample to sample, so that q⃛ jumps and q̈
// has kinks where no polynomial across them follows.
PlanSignals with_jerk_jumps(PlanSignals s, std::uint32_t at, std::uint32_t d, double J) {
  const double dt = s.period_us * 1e-6;
  double q[4] = {};
  for (std::size_t i = 0; i < s.plan_samples; ++i) {
    const std::size_t u = i - std::min<std::size_t>(i, at);
    q[3] = i < at ? 0.0 : u < d ? J : u < 3 * d ? -J : u < 4 * d ? J : 0.0;
    for (int o = 0; o < 4; ++o) s.samples[i][0][0][o][0] += q[o];
    q[0] += q[1] * dt + q[2] * dt * dt / 2 + q[3] * dt * dt * dt / 6;
    q[1] += q[2] * dt + q[3] * dt * dt / 2;
    q[2] += q[3] * dt;
  }
  return s;
}

TEST(TableCompiler, SmoothMotionGetsTheLargestGaps) {
  const PlanSignals s = test::synthetic_signals(2, true, 0.4);  // 1001 samples of a septic smoothstep
  const CompileResult r = compile_table(s, {kModel, 1}, Tolerances{});
  EXPECT_EQ(r.layout.largest_gap(), kMaxKnotGap);
  EXPECT_LT(r.layout.knots.size(), 1001u / 8);
  EXPECT_TRUE(measure_interpolation(r.table, s, kModel).within(Tolerances{}, true));
  const CompileResult every = compile_table(s, {kModel, 1}, Tolerances{}, 1);
  EXPECT_EQ(every.layout.knots.size(), 1001u);
  EXPECT_EQ(every.layout.largest_gap(), 1u);
  EXPECT_LT(r.table.size() * 5, every.table.size());
}

TEST(TableCompiler, KnotsCrowdWhereTheJerkJumps) {
  const PlanSignals s = with_jerk_jumps(test::synthetic_signals(1, false, 0.4), 520, 40, 200.0);
  const CompileResult r = compile_table(s, {kModel, 1}, Tolerances{});
  EXPECT_TRUE(measure_interpolation(r.table, s, kModel).within(Tolerances{}, false));
  const std::vector<std::uint32_t>& k = r.layout.knots;
  // q⃛ changes between samples n - 1 and n: a knot on either side, where the gaps around are long.
  for (const std::uint32_t n : {520u, 560u, 640u, 680u}) {
    EXPECT_TRUE(std::binary_search(k.begin(), k.end(), n - 1) && std::binary_search(k.begin(), k.end(), n))
        << "the jump at sample " << n;
    EXPECT_GT(largest_gap_near(r.layout, n + 2, 0), 16u) << "after the jump at " << n;
  }
  EXPECT_GT(largest_gap_near(r.layout, 100, 0), 32u) << "far from the jumps";
  // Without the pulse no knot is needed there.
  const CompileResult smooth = compile_table(test::synthetic_signals(1, false, 0.4), {kModel, 1}, Tolerances{});
  EXPECT_GT(largest_gap_near(smooth.layout, 520, 0), 16u);
  EXPECT_LT(smooth.layout.knots.size() + 4, k.size());
}

TEST(TableCompiler, TighterTolerancesTakeMoreKnots) {
  const PlanSignals s = test::synthetic_signals(2, true, 0.4);
  const std::size_t loose = compile_table(s, {kModel, 1}, Tolerances{}).layout.knots.size();
  const std::size_t tight = compile_table(s, {kModel, 1}, motion_tolerances(1e-7, 1e-5, 1e-3)).layout.knots.size();
  EXPECT_GT(tight, loose);
}

TEST(TableCompiler, RefusesTolerancesNoLayoutMeets) {
  const PlanSignals s = test::synthetic_signals(1, false, 0.1);
  try {
    compile_table(s, {kModel, 1}, motion_tolerances(1e-6, 1e-4, 1e-9));  // below q̈'s LSB (3.8e-6)
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no choice of knots 1..64 samples apart"), std::string::npos) << what;
    EXPECT_NE(what.find("joint_position         acceleration"), std::string::npos) << what;
  }
  EXPECT_THROW(compile_table(s, {kModel, 1}, Tolerances{}, 0), std::invalid_argument);
  EXPECT_THROW(compile_table(s, {kModel, 1}, Tolerances{}, kMaxKnotGap + 1), std::invalid_argument);
}

}  // namespace
}  // namespace cograsp::tables
