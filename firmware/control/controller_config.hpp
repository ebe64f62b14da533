// Everything the controller needs to know about one robot and the task, fixed at build time (the
// image) or made from a scenario (the host): the chain, gravity, the drives, the F/T sensor's place,
// the admittance (eqs. 6, 38), the position loop's gains and the supervisor's limits.
#pragma once

#include <cstdint>

#include "firmware/control/control_formats.hpp"
#include "firmware/model/chain.hpp"

namespace cograsp::control {

inline constexpr int kRobots = 2;
inline constexpr int kJoints = 6;

template <class P>
struct RobotConfig {
  using Q = typename P::Model;
  model::Chain<Q, kJoints> chain;                     // tool = contact frame
  num::Vec3<typename Q::LinearAcceleration> gravity;  // in the base frame
  // Drives: 1/G (joint angle per motor angle, sign included) and the motor torque limit.
  model::Array<typename P::InverseGear, kJoints> inverse_gear;
  model::Array<typename P::Hal::MotorTorque, kJoints> motor_torque_limit;
  // The F/T sensor frame in the contact frame.
  num::Mat3<typename Q::Real> sensor_rotation;
  num::Vec3<typename Q::Length> sensor_origin;
  // Admittance, eq. (6) in the contact frame: K_E = diag(k), D_E = diag(2 ξ_i sqrt(k_i m_i)),
  // M_E = diag(k_M) diag(Λ) (38, k_M per axis) with Λ from the table (admittance.hpp): the damping
  // gains hold 2 ξ_i √k_i / √k_M,i, inverse_k_M 1 / k_M,i.
  num::Vec3<typename P::LinearStiffness> stiffness_linear;
  num::Vec3<typename P::AngularStiffness> stiffness_angular;
  num::Vec3<typename P::DampingGainLinear> damping_gain_linear;
  num::Vec3<typename P::DampingGainAngular> damping_gain_angular;
  num::Vec3<typename Q::Ratio> inverse_k_M_linear;
  num::Vec3<typename Q::Ratio> inverse_k_M_angular;
  // Position loop: joint-side PD gains, and whether the motors lead the links by the table's planned
  // gear deflection (position_loop.hpp; false for a robot taken as rigid), whose size the table check
  // bounds by the torque limit over the gear stiffness (0 for a rigid drive).
  model::Array<typename P::PositionGain, kJoints> kp;
  model::Array<typename P::VelocityGain, kJoints> kd;
  bool lead_gear_deflection;
  model::Array<typename Q::Angle, kJoints> gear_deflection_max;
  // The table's envelope, checked at boot (tables/reader/table_envelope.hpp): the joint ranges and
  // the velocity and acceleration limits, each widened by the controller's margin.
  model::Array<typename Q::Angle, kJoints> q_min, q_max;
  model::Array<typename Q::AngularVelocity, kJoints> qd_max;
  model::Array<typename Q::AngularAcceleration, kJoints> qdd_max;
  // ... and the tool's bounds that follow from them (tables::ToolEnvelope).
  typename Q::Length tool_reach;
  typename Q::LinearVelocity tool_speed_max;
  typename Q::LinearAcceleration tool_acceleration_max;
  typename Q::AngularVelocity tool_angular_speed_max;
  typename Q::AngularAcceleration tool_angular_acceleration_max;
};

template <class P>
struct SupervisorConfig {
  using Q = typename P::Model;
  typename Q::Angle following_error_limit;                 // |q_c - q| beyond it: fault
  typename Q::Force grasp_force_min, grasp_force_max;      // safety band of the measured f_N while carrying
  typename Q::Force press_force_min, press_force_max;      // press is done when f_N stays in this band
  typename Q::Force planned_force_min, planned_force_max;  // a table's planned f_N must stay in this band
  typename Q::Force ft_force_range;                        // |f| at or beyond it counts as out of range
  typename Q::Torque ft_moment_range;
  std::uint32_t ft_stale_cycles;        // F/T counter unchanged this many cycles: stale
  std::uint32_t drive_timeout_cycles;   // drive feedback not fresh this many cycles: timeout
  std::uint32_t enable_timeout_cycles;  // drives not all enabled after this many cycles
  std::uint32_t tare_cycles_log2;       // F/T bias: the mean of 2^n samples before pressing
  std::uint32_t press_settle_cycles;    // f_N inside the press band this many cycles ends the press
  std::uint32_t press_timeout_cycles;
  std::int32_t hold_torque_shift;       // in hold the torque limit is the drive limit / 2^shift
  typename Q::Real singular_pivot_min;  // J^-1's smallest pivot below it: singular
};

// The grasp-force regulation (grasp_force.hpp); gain 0 is the paper's law (constant Δx).
template <class P>
struct GraspForceConfig {
  using Q = typename P::Model;
  typename P::ForceCorrectionGain gain;  // ω_I Δt / k₁: δ per cycle per newton of force error, m/N
  typename Q::Length step_max;           // the rate limit, per cycle
  typename Q::Length correction_max;     // |δ| reaching it: fault grasp_correction_limit
  typename Q::Force settle_tolerance;    // the press ends only with |f_N* − f_N| (low-passed) below it
  typename Q::Real settle_filter;        // 1 − e^(−2π f Δt): that low-pass (ringing of a real plant)
  bool penetration_profile;              // the table's Δx(t) − Δx0 deepens the penetration (not the paper's)
};

template <class P>
struct ControllerConfig {
  RobotConfig<P> robots[kRobots];
  SupervisorConfig<P> supervisor;
  GraspForceConfig<P> grasp_force;
  typename P::Seconds period;  // 400 µs
  std::uint32_t period_us;
  std::uint64_t model_hash;  // tables::model_hash of the robots, checked against the table's
};

}  // namespace cograsp::control
