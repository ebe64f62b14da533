// `cograsp plan --time-scale F`: the optimal motion slowed down F times, as a first run on a new cell
// would take it (a speed override of 1/F). The same path point by point, every time derivative of s
// divided by F's power, and verify judges it against the scenario's limits.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/verify.hpp"
#include "tests/support/joint_space_scenario.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::planner {
namespace {

double largest(const VerifyReport& v, const std::string& prefix) {
  double worst = 0;
  for (const LimitUse& u : v.uses)
    if (u.constraint.rfind(prefix, 0) == 0) worst = std::max(worst, u.worst);
  return worst;
}

TEST(TimeScale, TheSlowedPlanIsTheSamePathAtAFractionOfTheSpeed) {
  test::JointSpaceLimits l;
  for (int i = 0; i < 6; ++i) l.velocity_rad_s[i] = 2, l.acceleration_rad_s2[i] = 20, l.jerk_rad_s3[i] = 400;
  auto task = load_plan_task(test::joint_space_scenario(
      "time_scale", {{-0.4, -0.3, 0.2, 0.1, 0.5, -0.2}, {0.5, 0.4, -0.4, 0.6, -0.3, 0.4}}, l));
  PlanOptions o;
  const PlanResult r = make_plan(*task, o);
  const std::string optimal = test::scratch_path("time_scale_1").string();
  write_plan(optimal, *task, r, o);
  constexpr int F = 3;
  o.time_scale = F;
  const std::string slowed = test::scratch_path("time_scale_3").string();
  const nlohmann::json plan = write_plan(slowed, *task, r, o);

  EXPECT_DOUBLE_EQ(plan["duration_s"].get<double>(), F * r.profile.duration_s);
  EXPECT_EQ(plan["time_scale"].get<double>(), F);
  const PlanDirectory a = read_plan_directory(optimal), b = read_plan_directory(slowed);
  // Rest to rest at the controller period: the last sample is the first at or after the end.
  ASSERT_EQ(b.trajectory.samples() - 1, std::ceil(F * r.profile.duration_s / a.period_s - 1e-9));
  // Sample F i of the slowed plan is sample i of the optimal one, F times later and slower (the
  // optimal plan's last sample is at rest, stamped after its end).
  const double scale[4] = {1, 1.0 / F, 1.0 / (F * F), 1.0 / (F * F * F)};
  const char* const order[4] = {"r1_q", "r1_qd", "r1_qdd", "r1_qddd"};
  double worst[4] = {};
  for (std::size_t i = 0; i + 1 < a.trajectory.samples(); ++i)
    for (int k = 0; k < 4; ++k)
      for (int j = 1; j <= 6; ++j) {
        const std::string col = order[k] + std::to_string(j);
        const double fast = a.trajectory.rows[i][a.trajectory.column_index(col)];
        const double slow = b.trajectory.rows[F * i][b.trajectory.column_index(col)];
        worst[k] = std::max(worst[k], std::abs(slow - scale[k] * fast) / (1 + std::abs(fast)));
      }
  for (int k = 0; k < 4; ++k) EXPECT_LT(worst[k], 1e-9) << order[k];

  // Both pass verify; the slowed one uses a third of the velocity limit and a ninth of the
  // acceleration limit the optimal one uses.
  const VerifyReport va = verify_plan(optimal), vb = verify_plan(slowed);
  EXPECT_TRUE(va.passed()) << format_verify_report(va);
  EXPECT_TRUE(vb.passed()) << format_verify_report(vb);
  EXPECT_NEAR(largest(vb, "velocity"), largest(va, "velocity") / F, 1e-3);
  EXPECT_NEAR(largest(vb, "acceleration"), largest(va, "acceleration") / (F * F), 1e-3);
}

TEST(TimeScale, AFactorBelowOneIsRefused) {
  test::JointSpaceLimits l;
  for (int i = 0; i < 6; ++i) l.velocity_rad_s[i] = 2, l.acceleration_rad_s2[i] = 20, l.jerk_rad_s3[i] = 400;
  auto task = load_plan_task(
      test::joint_space_scenario("time_scale_fast", {{0, 0, 0, 0, 0, 0}, {0.3, 0.2, -0.1, 0.2, 0.1, 0.3}}, l));
  PlanOptions o;
  const PlanResult r = make_plan(*task, o);
  for (const double f : {0.5, 0.0, -2.0, std::nan("")}) {
    o.time_scale = f;
    EXPECT_THROW(write_plan(test::scratch_path("time_scale_bad").string(), *task, r, o), std::invalid_argument) << f;
  }
}

}  // namespace
}  // namespace cograsp::planner
