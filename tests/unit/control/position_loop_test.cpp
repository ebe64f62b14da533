// The position loop's lead by the gears' deflection (position_loop.hpp): standing still under gravity
// with the table's deflection τ/K (the drive file's gear stiffness), the loop with the lead adds
// K_P τ/K to the inverse dynamics τ (the motor must sit τ/K ahead of the link); without it (while
// q_c follows the measured q, when leading would only push the motor, or for a robot taken as
// rigid) it gives τ alone. A deflection rate adds K_D δ'.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/position_loop.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/control/controller_setup.hpp"

namespace cograsp::control {
namespace {

using P = DoubleControl;
using Q = P::Model;

PositionLoopOutput<P> stand_still(const RobotConfig<P>& c, const model::JointVector<double, kJoints>& q0,
                                  const tables::RobotReferenceT<Q>& ref, bool leading) {
  AdmittanceState<P> s{};
  s.q_c = q0;
  JointMeasurement<P> m{};
  m.q = q0;
  model::ChainKinematics<Q, kJoints> k{};
  model::forward_kinematics(c.chain, q0, k);
  PositionLoopOutput<P> out{};
  position_loop<P>(c, s, {}, k, m, {}, ref, leading, 0, out);
  return out;
}

TEST(PositionLoop, TheGearLeadIsKpTauOverKStandingStillAndNothingWithout) {
  const planner::PlanScenario scenario(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  const ControllerConfig<P> config = control_setup::double_config(scenario);
  const RobotConfig<P>& c = config.robots[0];
  const model::JointVector<double, kJoints> q0 = scenario.robot(0).initial_q();
  model::JointVector<double, kJoints> gravity{};
  model::ChainKinematics<Q, kJoints> k{};
  model::forward_kinematics(c.chain, q0, k);
  model::rnea(c.chain, k.local, model::RneaInput<Q, kJoints>{q0, {}, {}, c.gravity, {}}, gravity);
  tables::RobotReferenceT<Q> ref{};
  for (int j = 0; j < kJoints; ++j)
    ref.gear_deflection[j] =
        gravity[j] /
        scenario.robot(0).setup().robot.joints[static_cast<std::size_t>(j)].drive.gear_stiffness_N_m_per_rad;
  ASSERT_TRUE(c.lead_gear_deflection) << "the scenario's robots have elastic gears";
  RobotConfig<P> rigid = c;
  rigid.lead_gear_deflection = false;
  const PositionLoopOutput<P> led = stand_still(c, q0, ref, true), plain = stand_still(c, q0, ref, false),
                              as_rigid = stand_still(rigid, q0, ref, true);
  int lifted = 0;
  for (int j = 0; j < kJoints; ++j) {
    const double K =
        scenario.robot(0).setup().robot.joints[static_cast<std::size_t>(j)].drive.gear_stiffness_N_m_per_rad;
    ASSERT_GT(K, 0) << "the Racer 3 drive file gives every gear's stiffness";
    EXPECT_NEAR(as_rigid.joint_torque[j], gravity[j], 1e-9) << "joint " << j + 1;
    EXPECT_NEAR(plain.joint_torque[j], gravity[j], 1e-9) << "joint " << j + 1;
    EXPECT_NEAR(led.joint_torque[j], gravity[j] * (1 + c.kp[j] / K), 1e-9 * (1 + std::abs(gravity[j])))
        << "joint " << j + 1;
    lifted += std::abs(led.joint_torque[j] - plain.joint_torque[j]) > 1e-3;
  }
  EXPECT_GE(lifted, 2) << "the shoulder and elbow carry gravity: their lead is not zero";
}

TEST(PositionLoop, TheDeflectionRateLeadsByKd) {
  const planner::PlanScenario scenario(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  const ControllerConfig<P> config = control_setup::double_config(scenario);
  const RobotConfig<P>& c = config.robots[1];
  const model::JointVector<double, kJoints> q0 = scenario.robot(1).initial_q();
  tables::RobotReferenceT<Q> still{}, turning{};
  for (int j = 0; j < kJoints; ++j) turning.gear_deflection_rate[j] = 1e-3 * (j + 1);
  const PositionLoopOutput<P> a = stand_still(c, q0, still, true), b = stand_still(c, q0, turning, true);
  for (int j = 0; j < kJoints; ++j)
    EXPECT_NEAR(b.joint_torque[j] - a.joint_torque[j], c.kd[j] * 1e-3 * (j + 1), 1e-9) << "joint " << j + 1;
}

}  // namespace
}  // namespace cograsp::control
