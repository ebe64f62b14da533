// The fixed-point controller against its double instantiation on the same recorded inputs of a whole
// paper trajectory (the moderate plan and its table, made by the CLI tests): every motor torque
// command within 0.1 % of its drive's limit at every cycle, and the same modes throughout. The
// Coulomb friction of the feed-forward jumps where a compliant joint velocity changes sign; where
// the two controllers put that change in different cycles, their commands must differ by exactly
// that jump (to the same 0.1 %).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "firmware/model/rnea.hpp"
#include "tests/support/control_replay.hpp"

namespace cograsp::test {
namespace {

std::string plan_dir() {
  const char* d = std::getenv("COGRASP_PLAN_DIR");
  return d ? d : "";
}

TEST(FixedVsDouble, TorqueCommandsOverAWholePaperTrajectory) {
  if (plan_dir().empty()) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const ControlReplay replay(plan_dir());
  ASSERT_EQ(replay.table_status, tables::TableError::ok) << tables::describe(replay.table_status);
  control::FixedController fixed(replay.fixed_config, *replay.interpolator);
  DoubleController reference(replay.double_config, *replay.double_references);
  fixed.boot(replay.table_status);
  reference.boot(replay.table_status);

  double worst = 0, worst_joint_torque = 0;
  int worst_robot = 0, worst_joint = 0;
  std::uint32_t worst_cycle = 0, follow_cycles = 0, sign_changes = 0;
  const std::uint32_t cycles = 64 + 400 + replay.interpolator->sample_count() + 200;
  for (std::uint32_t n = 0; n < cycles; ++n) {
    const control::FixedCycleInputs in = replay.inputs(fixed);
    control::FixedCycleOutputs out_f{};
    control::CycleOutputs<control::DoubleControl> out_d{};
    fixed.step(in, out_f);
    reference.step(to_double(in), out_d);
    ASSERT_EQ(fixed.mode(), reference.mode()) << "cycle " << n;
    ASSERT_EQ(fixed.fault().fault, control::Fault::none)
        << "cycle " << n << ": " << control::describe(fixed.fault().fault) << " robot " << int(fixed.fault().robot)
        << " channel " << int(fixed.fault().channel);
    follow_cycles += fixed.mode() == control::Mode::follow;
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j) {
        const auto& rc = replay.double_config.robots[r];
        const double limit = rc.motor_torque_limit[j];
        auto dry = rc.chain.drives[j];  // the drive's Coulomb friction alone
        dry.viscous = 0;
        const auto coulomb = [&](double qd) { return model::drive_friction(dry, qd); };
        const double jump = (coulomb(num::to_double(fixed.robot(r).admittance.dq_c[j])) -
                             coulomb(reference.robot(r).admittance.dq_c[j])) *
                            rc.inverse_gear[j];
        sign_changes += jump != 0;
        const double e = std::abs(num::to_double(out_f.drives[r][j].torque) - out_d.drives[r][j].torque - jump) / limit;
        worst_joint_torque = std::max(worst_joint_torque, std::abs(out_d.drives[r][j].torque) / limit);
        if (e > worst) worst = e, worst_robot = r, worst_joint = j, worst_cycle = n;
      }
  }
  std::printf(
      "worst |fixed - double| motor torque: %.4f %% of the limit (robot %d, joint %d, cycle %u); "
      "largest command %.1f %% of its limit; %u cycles following; %u joint-cycles with the Coulomb step in one "
      "controller only\n",
      100 * worst, worst_robot + 1, worst_joint + 1, worst_cycle, 100 * worst_joint_torque, follow_cycles,
      sign_changes);
  EXPECT_EQ(follow_cycles + 1, replay.interpolator->sample_count()) << "the whole table was followed";
  EXPECT_EQ(fixed.mode(), control::Mode::hold_end);
  EXPECT_LE(worst, 3e-4);  // measured 0.0052 % to 0.0089 % of the limit on the plans of the last sessions
}

}  // namespace
}  // namespace cograsp::test
