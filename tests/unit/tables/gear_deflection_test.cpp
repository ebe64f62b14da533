// The table's gear deflection (plan_signals.cpp) on the moderate paper plan, recomputed another way:
// the gear carries the link side of the joint torque, which is the inverse dynamics of the chain
// with its drives taken out (no rotor inertia, no friction) plus the contact's share of the plan's
// torque (the csv's τ less the full chain's inverse dynamics without a wrench). Its rate is the
// central difference of the deflection, zero at the first and last sample (held at rest).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "firmware/model/kinematics.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/num/scalar_double.hpp"
#include "tables/compiler/plan_signals.hpp"

namespace cograsp::tables {
namespace {

TEST(GearDeflection, IsTheLinkSideTorqueOverTheGearStiffness) {
  const char* dir = std::getenv("COGRASP_PLAN_DIR");
  if (!dir) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const planner::PlanDirectory plan = planner::read_plan_directory(dir);
  const planner::PlanScenario scenario(plan.scenario_file());
  const PlanSignals signals = plan_signals(plan, scenario);
  using DQ = model::DoubleQuantities;
  double largest = 0;
  for (int r = 0; r < 2; ++r) {
    const auto& full = scenario.robot(r).chain();
    auto rigid = full;  // the links alone: the drives' inertia and friction sit on the motor side
    for (auto& d : rigid.drives) d.rotor_inertia = d.viscous = d.coulomb_positive = d.coulomb_negative = 0;
    const auto gravity = num::transpose_times(scenario.setup(r).base_in_world.rotation, scenario.gravity_m_s2());
    for (std::size_t i = 0; i < plan.trajectory.samples(); i += 7) {
      model::JointVector<double, 6> q{}, qd{}, qdd{}, tau_full{}, tau_links{};
      for (int j = 0; j < 6; ++j) {
        q[j] = plan.trajectory.rows[i][plan.trajectory.layout.joint_column(r, 0, j)];
        qd[j] = plan.trajectory.rows[i][plan.trajectory.layout.joint_column(r, 1, j)];
        qdd[j] = plan.trajectory.rows[i][plan.trajectory.layout.joint_column(r, 2, j)];
      }
      model::ChainKinematics<DQ, 6> k{};
      model::forward_kinematics(full, q, k);
      model::rnea(full, k.local, model::RneaInput<DQ, 6>{q, qd, qdd, gravity, {}}, tau_full);
      model::rnea(rigid, k.local, model::RneaInput<DQ, 6>{q, qd, qdd, gravity, {}}, tau_links);
      for (int j = 0; j < 6; ++j) {
        const double K = scenario.setup(r).robot.joints[static_cast<std::size_t>(j)].drive.gear_stiffness_N_m_per_rad;
        const double contact = plan.trajectory.rows[i][plan.trajectory.layout.joint_column(r, 4, j)] - tau_full[j];
        const double expected = (tau_links[j] + contact) / K;
        EXPECT_NEAR(signals.samples[i][r][8][0][j], expected, 1e-9 * (1 + std::abs(expected)))
            << "robot " << r + 1 << " joint " << j + 1 << " sample " << i;
        largest = std::max(largest, std::abs(expected));
      }
    }
  }
  EXPECT_GT(largest, 1e-3) << "the plan's torques deflect the gears by milliradians";
}

TEST(GearDeflection, ItsRateIsTheDifferenceAndZeroAtRest) {
  const char* dir = std::getenv("COGRASP_PLAN_DIR");
  if (!dir) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const planner::PlanDirectory plan = planner::read_plan_directory(dir);
  const PlanSignals s = plan_signals(plan, planner::PlanScenario(plan.scenario_file()));
  const std::size_t n = s.plan_samples;
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(s.samples[0][r][8][1][j], 0.0);
      EXPECT_EQ(s.samples[n - 1][r][8][1][j], 0.0);
      for (std::size_t i = 1; i + 1 < n; i += 11) {
        const double fd = (s.samples[i + 1][r][8][0][j] - s.samples[i - 1][r][8][0][j]) / (2 * plan.period_s);
        EXPECT_NEAR(s.samples[i][r][8][1][j], fd, 1e-12);
      }
    }
}

}  // namespace
}  // namespace cograsp::tables
