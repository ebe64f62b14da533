// The paper's two scenarios plan: the motion respects every limit at points between the
// checkpoints too (coefficients recomputed there), the fast jerk limits give the faster motion, and
// a grasp that friction cannot hold is reported as infeasible, naming the constraint.
#include <gtest/gtest.h>

#include "planner_host/planner/plan.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scenario_edit.hpp"

namespace cograsp::planner {
namespace {

struct Planned {
  std::unique_ptr<PlanTask> task;
  PlanResult result;
};

Planned plan_of(const std::string& file) {
  Planned p{load_plan_task(file), {}};
  p.result = make_plan(*p.task, PlanOptions{});
  return p;
}

// The largest use of any limit along the profile, at 2000 instants between and at checkpoints,
// with the coefficients recomputed from the task model at each s.
double worst_ratio(Planned& p) {
  const auto samples = sample_profile(p.result.profile, p.result.profile.duration_s / 2000);
  double worst = 0;
  for (const ProfileSample& x : samples) {
    if (!(x.z > 0)) continue;
    const PathState st = p.task->at(x.s);
    const double ddz = 2 * x.sdddot / std::sqrt(x.z);
    worst = std::max(worst, p.result.problem.worst(st.coefficients, x.z, x.dz, ddz, true).value);
  }
  return worst;
}

TEST(PaperPlan, BothScenariosPlanWithinTheLimitsAndFastIsFaster) {
  Planned moderate = plan_of(test::source_path("examples/paper_moderate.yaml"));
  Planned fast = plan_of(test::source_path("examples/paper_fast.yaml"));
  const double wm = worst_ratio(moderate), wf = worst_ratio(fast);
  std::printf("moderate: t_e %.4f s (bound %.4f s), largest use of a limit %.4f; fast: t_e %.4f s, %.4f\n",
              moderate.result.profile.duration_s, moderate.result.bound.duration_s, wm, fast.result.profile.duration_s,
              wf);
  EXPECT_LE(wm, 1.01);
  EXPECT_LE(wf, 1.01);
  EXPECT_LT(fast.result.profile.duration_s, moderate.result.profile.duration_s);
  EXPECT_GE(moderate.result.profile.duration_s, moderate.result.bound.duration_s);
  EXPECT_GE(fast.result.profile.duration_s, fast.result.bound.duration_s);
  // Regression bounds: 0.1 % above the t_e measured (0.33312 s, 0.25686 s; docs/planner.md).
  EXPECT_LE(moderate.result.profile.duration_s, 0.33312 * 1.001);
  EXPECT_LE(fast.result.profile.duration_s, 0.25686 * 1.001);
}

double t_e(const std::string& file, int N_s, int N_z, bool refine) {
  auto task = load_plan_task(file);
  PlanOptions o;
  o.N_s = N_s;
  o.N_z = N_z;
  o.refine = refine;
  return make_plan(*task, o).profile.duration_s;
}

// A finer grid gives a plan at least as good (issue 21: never more than 0.2 % slower): the refined
// moderate plan at N_s 52 and 102. DP3 alone did not have that property: at N_s 202 its t_e was
// 8 % above the one at 102 (0.3717 against 0.3430 s), the z range one interval reaches under the
// jerk limit shrinking with h² while its buckets stay as wide.
TEST(PaperPlan, AFinerGridGivesAPlanAtLeastAsGood) {
  const std::string moderate = test::source_path("examples/paper_moderate.yaml");
  const double coarse = t_e(moderate, 52, 1020, true), fine = t_e(moderate, 102, 1020, true);
  std::printf("refined: N_s 52 %.5f s, 102 %.5f s\n", coarse, fine);
  EXPECT_LE(fine, coarse * 1.002);
  const double dp3 = t_e(moderate, 102, 1020, false), dp3_fine = t_e(moderate, 202, 1020, false);
  std::printf("DP3 alone: N_s 102 %.5f s, 202 %.5f s\n", dp3, dp3_fine);
  EXPECT_GT(dp3_fine, dp3 * 1.002);
}

TEST(PaperPlan, AGraspFrictionCannotHoldIsInfeasibleAtRest) {
  // μ f_N = 5 N < m g / 2
  const std::string file = test::edited_scenario(
      "examples/paper_moderate.yaml", "slippery",
      {{"friction: {friction_angle_deg: 28, safety_factor: 0.9}", "friction: {coefficient: 0.05}"}});
  auto task = load_plan_task(file);
  try {
    make_plan(*task, PlanOptions{});
    FAIL() << "planned a grasp that cannot hold";
  } catch (const Infeasibility& e) {
    EXPECT_NE(std::string(e.what()).find("at s = 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("friction cone"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cograsp::planner
