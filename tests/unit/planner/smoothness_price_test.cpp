// `cograsp plan --smoothness W`: the refinement's price on the path jerk's variation. A higher price
// gives a smoother plan (the joints' jerk variation, measured on the controller samples), paid in
// time but never beyond DP3's t_e; a price that is negative or not a number is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_task.hpp"
#include "planner_host/planner/sampled_trajectory.hpp"
#include "planner_host/planner/smoothness.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::planner {
namespace {

struct Priced {
  double t_e, dp3_t_e, variation;
  nlohmann::json plan;
};

Priced plan_priced(double weight) {
  auto task = load_plan_task(test::source_path("examples/paper_moderate.yaml"));
  PlanOptions o;
  o.smoothness_weight = weight;
  const PlanResult r = make_plan(*task, o);
  const Smoothness m = measure_smoothness(*task, r.problem, sample_profile(r.profile, task->settings().period_s));
  const nlohmann::json plan = write_plan(test::scratch_path("smoothness_price").string(), *task, r, o);
  return {r.profile.duration_s, r.dp3_profile.duration_s, m.jerk_variation_in_limits, plan};
}

TEST(SmoothnessPrice, AHigherPriceGivesASmootherPlanNeverSlowerThanDp3) {
  const Priced standard = plan_priced(1e-3), smooth = plan_priced(1);
  std::printf("price 1e-3: t_e %.5f s, jerk variation %.1f limits; price 1: %.5f s, %.1f (DP3 %.5f s)\n", standard.t_e,
              standard.variation, smooth.t_e, smooth.variation, smooth.dp3_t_e);
  EXPECT_LT(smooth.variation, 0.75 * standard.variation);
  EXPECT_EQ(smooth.plan["smoothness_weight"], 1.0);  // plan.json records the price and what it bought
  EXPECT_NEAR(smooth.plan["smoothness"]["plan"]["jerk_variation_in_limits"].get<double>(), smooth.variation,
              1e-9 * smooth.variation);
  EXPECT_GE(smooth.t_e, standard.t_e);
  EXPECT_LE(smooth.t_e, smooth.dp3_t_e);
}

TEST(SmoothnessPrice, ANegativeOrNanPriceIsRefused) {
  for (const double w : {-0.1, std::nan("")}) {
    auto task = load_plan_task(test::source_path("examples/joint_line.yaml"));
    PlanOptions o;
    o.smoothness_weight = w;
    EXPECT_THROW(make_plan(*task, o), std::invalid_argument) << w;
  }
}

}  // namespace
}  // namespace cograsp::planner
