// The joint position loop of one robot (section III): inverse dynamics at (q_c, q'_c, q''_c) with the
// measured contact wrench as feed-forward τ (eq. 8, Q = M w + g - Q_E), plus PD on (q_c + δ - q,
// q'_c + δ' - q'), through 1/G to motor torques, saturated to the drive limit (reduced by 2^shift
// when holding). q is the motor side's (the encoders are on the motors): with elastic gears the link
// sits δ = τ_s/K behind it, so the motor is led by the table's planned deflection and its rate. The
// plan's, not this cycle's τ: a lead from the measured wrench turned the F/T's ringing, times
// K_D/(K Δt) ≈ 20, into 300 Hz torque oscillations. Without the lead (`leading` false) while q_c
// follows the measured q: leading the motor then would only push it, q_c after it.
#pragma once

#include "firmware/control/admittance.hpp"
#include "firmware/model/rnea.hpp"

namespace cograsp::control {

template <class P>
struct JointMeasurement {
  using Q = typename P::Model;
  model::JointVector<typename Q::Angle, kJoints> q;
  model::JointVector<typename Q::AngularVelocity, kJoints> dq;
};

template <class T>
constexpr T clamp_symmetric(T x, T limit) {
  return num::select(x > limit, limit, num::select(x < -limit, -limit, x));
}

template <class P>
struct PositionLoopOutput {
  using Q = typename P::Model;
  model::JointVector<typename Q::Torque, kJoints> joint_torque;  // before the gear, unsaturated
  model::Array<typename P::Hal::MotorTorque, kJoints> motor_torque;
  std::uint8_t saturated;  // bit j: joint j's motor torque hit its limit
};

template <class P>
constexpr void position_loop(const RobotConfig<P>& c, const AdmittanceState<P>& s,
                             const model::JointVector<typename P::Model::AngularAcceleration, kJoints>& ddq_c,
                             const model::ChainKinematics<typename P::Model, kJoints>& k_c,
                             const JointMeasurement<P>& m, const model::ToolWrench<typename P::Model>& h,
                             const tables::RobotReferenceT<typename P::Model>& ref, bool leading, int limit_shift,
                             PositionLoopOutput<P>& out) {
  using Q = typename P::Model;
  using Torque = typename Q::Torque;
  using Angle = typename Q::Angle;
  using AngVel = typename Q::AngularVelocity;
  using MotorTorque = typename P::Hal::MotorTorque;
  model::RneaInput<Q, kJoints> in{s.q_c, s.dq_c, ddq_c, c.gravity, h};
  model::rnea(c.chain, k_c.local, in, out.joint_torque);
  out.saturated = 0;
  const bool lead = leading && c.lead_gear_deflection;
  for (int j = 0; j < kJoints; ++j) {
    const Angle deflection = num::select(lead, ref.gear_deflection[j], num::zero<Angle>());
    const AngVel deflection_rate = num::select(lead, ref.gear_deflection_rate[j], num::zero<AngVel>());
    const Torque tau = out.joint_torque[j] + num::narrow<Torque>(c.kp[j] * (s.q_c[j] + deflection - m.q[j])) +
                       num::narrow<Torque>(c.kd[j] * (s.dq_c[j] + deflection_rate - m.dq[j]));
    out.joint_torque[j] = tau;
    const MotorTorque motor = num::narrow<MotorTorque>(tau * c.inverse_gear[j]);
    const MotorTorque limit = num::shift_down(c.motor_torque_limit[j], limit_shift);
    out.motor_torque[j] = clamp_symmetric(motor, limit);
    out.saturated |= static_cast<std::uint8_t>((motor > limit || motor < -limit) << j);
  }
}

}  // namespace cograsp::control
