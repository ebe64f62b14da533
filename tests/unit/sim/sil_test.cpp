// The SIL bench on the moderate paper plan with the nominal model (issue 8's acceptance): the grasp
// force builds up to what penetration and stiffness predict, then stays inside 80…120 N while the
// box is carried, slip stays below 0.5 mm, nothing drops.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sim/bench/sil_bench.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {
namespace {

const SilResult& moderate() {
  static const SilResult r = [] {
    const char* d = std::getenv("COGRASP_PLAN_DIR");
    return d ? run_sil(planner::read_plan_directory(d), SilOptions{}) : SilResult{};
  }();
  return r;
}

TEST(Sil, StaticGraspSettlesAtTheForceOfPenetrationAndStiffness) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const SilResult& r = moderate();
  // The last cycle of the press: the admittance (k_1 = 1e4 N/m, Δx = 10 mm) in series with the pad
  // (2e5 N/m): f_N = k_1 Δx / (1 + k_1 / k_c).
  const SilSample* last_press = nullptr;
  for (const SilSample& x : r.samples)
    if (x.mode == 3) last_press = &x;
  ASSERT_NE(last_press, nullptr);
  const double predicted = 1e4 * 0.010 / (1 + 1e4 / ContactModel{}.stiffness_N_m);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(last_press->fN[i], predicted, 0.01 * predicted) << "contact " << i + 1;
}

TEST(Sil, ModeratePaperPlanHoldsTheGraspInsideTheForceBand) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const SilResult& r = moderate();
  std::printf("%s\n", r.summary.dump(2).c_str());
  EXPECT_TRUE(r.held);
  EXPECT_EQ(r.summary["fN_out_of_bounds_s"].get<double>(), 0.0);
  for (const auto& c : r.summary["contacts"]) {
    EXPECT_GE(c["fN_min"].get<double>(), 80.0);
    EXPECT_LE(c["fN_max"].get<double>(), 120.0);
  }
  EXPECT_LT(r.summary["slip_max_m"].get<double>(), 0.5e-3);
  EXPECT_FALSE(r.summary["dropped"].get<bool>());
  EXPECT_EQ(r.summary["final_mode"], "hold_end");
}

}  // namespace
}  // namespace cograsp::sim
