// The joint position loop of one robot (section III): inverse dynamics at (q_c, q'_c, q''_c) with the
// measured contact wrench as feed-forward τ (eq. 8, Q = M w + g - Q_E), plus PD on (q_c + τ/K - q,
// q'_c + τ'/K - q'), through 1/G to motor torques, saturated to the drive limit (reduced by 2^shift
// when holding). q is the motor side's (the encoders are on the motors): with elastic gears the link
// sits τ/K behind it, so the motor is led by that deflection, τ' by the difference over a cycle. The
// lead enters as torques, K_P τ/K + K_D (τ − τ_prev)/(K Δt) = a τ − b τ_prev: two products, one
// rounding. Without the lead (kLead false) while q_c follows the measured q: leading the motor then
// would only push it, q_c after it.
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
  model::JointVector<typename P::Model::Torque, kJoints> feed_forward;  // τ of this cycle (the next one's τ_prev)
  std::uint8_t saturated;                                               // bit j: joint j's motor torque hit its limit
};

template <class P, bool kLead = true>
constexpr void position_loop(const RobotConfig<P>& c, const AdmittanceState<P>& s,
                             const model::JointVector<typename P::Model::AngularAcceleration, kJoints>& ddq_c,
                             const model::ChainKinematics<typename P::Model, kJoints>& k_c,
                             const JointMeasurement<P>& m, const model::ToolWrench<typename P::Model>& h,
                             int limit_shift, PositionLoopOutput<P>& out) {
  using Q = typename P::Model;
  using Torque = typename Q::Torque;
  using MotorTorque = typename P::Hal::MotorTorque;
  model::RneaInput<Q, kJoints> in{s.q_c, s.dq_c, ddq_c, c.gravity, h};
  model::rnea(c.chain, k_c.local, in, out.joint_torque);
  out.saturated = 0;
  for (int j = 0; j < kJoints; ++j) {
    const Torque ff = out.joint_torque[j];
    const Torque lead =
        kLead ? num::narrow<Torque>(c.lead_now[j] * ff - c.lead_before[j] * out.feed_forward[j]) : num::zero<Torque>();
    out.feed_forward[j] = ff;
    const Torque tau = ff + num::narrow<Torque>(c.kp[j] * (s.q_c[j] - m.q[j])) +
                       num::narrow<Torque>(c.kd[j] * (s.dq_c[j] - m.dq[j])) + lead;
    out.joint_torque[j] = tau;
    const MotorTorque motor = num::narrow<MotorTorque>(tau * c.inverse_gear[j]);
    const MotorTorque limit = num::shift_down(c.motor_torque_limit[j], limit_shift);
    out.motor_torque[j] = clamp_symmetric(motor, limit);
    out.saturated |= static_cast<std::uint8_t>((motor > limit || motor < -limit) << j);
  }
}

}  // namespace cograsp::control
