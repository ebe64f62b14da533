// The SIL bench on the moderate paper plan with the nominal model (issue 8's acceptance): the grasp
// force builds up to what penetration and stiffness predict, then stays inside 80…120 N while the
// box is carried, slip stays below 0.5 mm, nothing drops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "sim/bench/sil_bench.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {
namespace {

SilResult run(std::optional<scenario::GraspControlLaw> law, std::optional<scenario::PlantModel> plant = {}) {
  const char* d = std::getenv("COGRASP_PLAN_DIR");
  SilOptions o;
  o.grasp_control = law;
  o.plant = plant;
  return d ? run_sil(planner::read_plan_directory(d), o) : SilResult{};
}

const SilResult& moderate() {  // on the default, realistic plant
  static const SilResult r = run(std::nullopt);
  return r;
}

const SilResult& moderate_on_the_ideal_plant() {
  static const SilResult r = run(std::nullopt, scenario::PlantModel::ideal);
  return r;
}

const SilSample* last_press(const SilResult& r) {
  const SilSample* last = nullptr;
  for (const SilSample& x : r.samples)
    if (x.mode == 3) last = &x;
  return last;
}

// The paper's law: at the last cycle of the press, the admittance (k_1 = 1e4 N/m, Δx = 10 mm) in
// series with the pad (2e5 N/m), f_N = k_1 Δx / (1 + k_1 / k_c) = 95.2 N.
TEST(Sil, StaticGraspSettlesAtTheForceOfPenetrationAndStiffness) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const SilResult r = run(scenario::GraspControlLaw::paper);
  const SilSample* last = last_press(r);
  ASSERT_NE(last, nullptr);
  const double predicted = 1e4 * 0.010 / (1 + 1e4 / ContactModel{}.stiffness_N_m);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(last->fN[i], predicted, 0.01 * predicted) << "contact " << i + 1;
  EXPECT_EQ(r.summary["grasp_control"]["law"], "paper");
}

// The regulated law (the scenario's default) presses with the grasp-force profile's penetration,
// which holds the pad's compression: the press ends on the planned 100 N, within a newton, 4.8 N above
// the paper law's (so the two runs differ where they must), and the regulation's δ has nothing left
// to correct on the nominal, ideal plant (the 0.5 mm compression, Δx k_1 / k_c, is the profile's).
TEST(Sil, RegulatedPressSettlesOnThePlannedForce) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const SilSample* last = last_press(moderate_on_the_ideal_plant());
  ASSERT_NE(last, nullptr);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(last->fN[i], last->fN_planned[i], 1.0) << "contact " << i + 1;
    EXPECT_NEAR(last->fN_planned[i], 100.0, 1e-6);
    EXPECT_NEAR(last->correction[i], 0.0, 0.05e-3) << "contact " << i + 1;
  }
  EXPECT_EQ(moderate_on_the_ideal_plant().summary["grasp_control"]["law"], "regulated");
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

// The realistic plant's gears: while the controller only follows the measured q (enabling, tare)
// it does not lead the motors by the gears' deflection, so the pads stand still and the tare sees no
// contact force (with the lead on, the motors drove the pads 10.6 N into the box during the tare).
TEST(Sil, TheTareOnTheRealisticPlantSeesNoContactForce) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  SilOptions o;
  o.plant = scenario::PlantModel::realistic;
  o.time_limit_s = 0.03;  // past the tare (0.4 … 26 ms)
  const SilResult r = run_sil(planner::read_plan_directory(std::getenv("COGRASP_PLAN_DIR")), o);
  int taring = 0;
  for (const SilSample& x : r.samples) {
    if (x.mode != 2) continue;
    ++taring;
    for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(x.fN[i]), 1.0) << "t = " << x.t << " s, contact " << i + 1;
  }
  EXPECT_GT(taring, 50);
}

// The integrator's default tolerance is converged where the summary looks: a run 1000 times tighter
// (absolute tolerances too) moves the force extremes by less than 0.02 N and the slip by less than
// 1 µm (docs/sil.md, Speed: 0.005 N and 0.6 µm measured), and it takes more steps for it. On the
// ideal plant. On the realistic one the closed loop's extremes move by 0.06 N between 1e-6 and 1e-10,
// and by up to 0.16 N when one state's tolerance alone is made ten times tighter: a last-bit
// difference flips a count of the quantised sensing and the fixed-point controller carries it on
// (docs/sil.md).
TEST(Sil, TheDefaultIntegrationToleranceIsConverged) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  SilOptions o;
  o.plant = scenario::PlantModel::ideal;
  o.integration_tolerance = 1e-9;
  const SilResult tight = run_sil(planner::read_plan_directory(std::getenv("COGRASP_PLAN_DIR")), o);
  const SilResult& r = moderate_on_the_ideal_plant();
  for (int i = 0; i < 2; ++i)
    for (const char* k : {"fN_min", "fN_max"})
      EXPECT_NEAR(r.summary["contacts"][i][k].get<double>(), tight.summary["contacts"][i][k].get<double>(), 0.02)
          << k << " contact " << i + 1;
  EXPECT_NEAR(r.summary["slip_max_m"].get<double>(), tight.summary["slip_max_m"].get<double>(), 1e-6);
  EXPECT_GT(tight.summary["integrator_steps"].get<long>(), 2 * r.summary["integrator_steps"].get<long>());
}

}  // namespace
}  // namespace cograsp::sim

namespace cograsp::sim {
namespace {

SilResult moderate_with(const SilOptions& o) {
  return run_sil(planner::read_plan_directory(std::getenv("COGRASP_PLAN_DIR")), o);
}

double largest_torque_difference(const SilResult& a, const SilResult& b) {
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i)
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j) d = std::max(d, std::abs(a.samples[i].tau[r][j] - b.samples[i].tau[r][j]));
  return d;
}

// A centre of mass 5 mm off the planned one (along the faces, where it loads the grasp with a
// moment): the robots carry a different load, and the object's error from its path is measured at
// the planned centre, not counted 5 mm too high.
TEST(SilVariations, ACentreOfMassOffTheGraspLoadsTheRobotsButIsNoPathError) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  SilOptions o;
  o.com_offset_m = {0, 0, 0.005};
  const SilResult off = moderate_with(o);
  EXPECT_TRUE(off.held);
  EXPECT_GT(largest_torque_difference(off, moderate()), 0.01);  // N m: another load
  const double e0 = moderate().summary["object_pose_error_max_m"].get<double>();
  const double e1 = off.summary["object_pose_error_max_m"].get<double>();
  EXPECT_LT(std::abs(e1 - e0), 0.001) << e0 << " m nominal, " << e1 << " m with the offset";
}

// One lost frame per 100 cycles: the controller sees a stale sample now and then and the grasp
// holds; the same seed repeats the run, another seed loses other frames.
TEST(SilVariations, LostFramesChangeTheRunRepeatablyAndTheGraspHolds) {
  if (!std::getenv("COGRASP_PLAN_DIR")) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  SilOptions o;
  o.lost_frame_every = 100;
  const SilResult a = moderate_with(o), b = moderate_with(o);
  o.lost_frame_seed = 2;
  const SilResult c = moderate_with(o);
  EXPECT_TRUE(a.held);
  EXPECT_GT(largest_torque_difference(a, moderate()), 0.0);
  EXPECT_EQ(largest_torque_difference(a, b), 0.0);
  EXPECT_GT(largest_torque_difference(a, c), 0.0);
}

}  // namespace
}  // namespace cograsp::sim
