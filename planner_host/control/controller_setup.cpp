#include "planner_host/control/controller_setup.hpp"

#include <cmath>
#include <stdexcept>

#include "firmware/model/mass_matrix.hpp"
#include "firmware/num/fixed_host.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/robot/fixed_chain.hpp"

namespace cograsp::control_setup {
namespace {

using robot::from_double;
using robot::from_double_m;
using robot::from_double_v;

// Bounds of the tool's motion for any motion inside the joint limits: the reach R is the sum of the
// chain's offsets (joint origins and the tool), |ω| <= Σ q̇_max, |ω̇| <= Σ q̈_max + (Σ q̇_max)²,
// |v| <= R Σ q̇_max, |a| <= R (Σ q̈_max + 2 (Σ q̇_max)²) (centripetal and Coriolis terms).
void set_tool_bounds(control::RobotConfig<control::DoubleControl>& rc, double factor) {
  auto length = [](const num::Vec3<double>& v) { return std::sqrt(num::dot(v, v)); };
  double reach = length(rc.chain.tool.origin), speed = 0, acceleration = 0;
  for (int j = 0; j < 6; ++j) {
    reach += length(rc.chain.joints[j].origin);
    speed += rc.qd_max[j];
    acceleration += rc.qdd_max[j];
  }
  rc.tool_reach = reach * factor;
  rc.tool_speed_max = reach * speed * factor;
  rc.tool_acceleration_max = reach * (acceleration + 2 * speed * speed) * factor;
  rc.tool_angular_speed_max = speed * factor;
  rc.tool_angular_acceleration_max = (acceleration + speed * speed) * factor;
}

}  // namespace

control::ControllerConfig<control::DoubleControl> double_config(const planner::PlanScenario& scenario,
                                                                const ControllerSettings& st) {
  const scenario::Scenario* grasp = scenario.grasp();
  if (grasp == nullptr)
    throw std::invalid_argument("the controller needs a cooperative-grasping scenario (two robots)");
  control::ControllerConfig<control::DoubleControl> c{};
  const double w = 2 * M_PI * st.position_bandwidth_hz;
  for (int r = 0; r < control::kRobots; ++r) {
    const task::RobotKinematics& k = scenario.robot(r);
    auto& rc = c.robots[r];
    rc.chain = k.chain();
    rc.gravity = num::transpose_times(k.setup().base_in_world.rotation, scenario.gravity_m_s2());
    model::ChainKinematics<model::DoubleQuantities, 6> kin{};
    model::forward_kinematics(rc.chain, k.initial_q(), kin);
    model::JointMatrix<double, 6> M{};
    model::mass_matrix(rc.chain, kin.local, M);
    for (int j = 0; j < 6; ++j) {
      const double G = rc.chain.drives[j].gear_ratio;
      if (std::abs(G) < 1) throw std::invalid_argument("drive gear ratio below 1 for robot " + k.setup().name);
      rc.inverse_gear[j] = 1 / G;
      rc.motor_torque_limit[j] = k.setup().limits.torque_N_m[j] / std::abs(G);
      rc.kp[j] = w * w * M[j][j];
      rc.kd[j] = 2 * w * M[j][j];
      const double K = k.setup().robot.joints[static_cast<std::size_t>(j)].drive.gear_stiffness_N_m_per_rad;
      rc.lead_gear_deflection = rc.lead_gear_deflection || (st.gear_deflection && K > 0);
      // The table's deflection may reach the torque limit's over K, with the table's limit factor.
      rc.gear_deflection_max[j] = K > 0 ? k.setup().limits.torque_N_m[j] / K * st.table_limit_factor : 0.0;
      const robot::JointLimits& range = k.setup().robot.joints[static_cast<std::size_t>(j)].limits;
      rc.q_min[j] = range.lower_rad - st.table_range_margin_rad;
      rc.q_max[j] = range.upper_rad + st.table_range_margin_rad;
      rc.qd_max[j] = k.setup().limits.velocity_rad_s[j] * st.table_limit_factor;
      rc.qdd_max[j] = k.setup().limits.acceleration_rad_s2[j] * st.table_limit_factor;
    }
    set_tool_bounds(rc, st.table_limit_factor);
    rc.sensor_rotation = num::identity3(1.0);  // the sensor frame is the contact frame (assumed)
    rc.sensor_origin = {0, 0, 0};
    const auto& a = grasp->admittance;
    rc.stiffness_linear = {a.K_E[0], a.K_E[1], a.K_E[2]};
    rc.stiffness_angular = {a.K_E[3], a.K_E[4], a.K_E[5]};
    for (int i = 0; i < 3; ++i) {
      rc.damping_gain_linear[i] = 2 * a.xi[i] * std::sqrt(a.K_E[i] / a.k_M[i]);
      rc.damping_gain_angular[i] = 2 * a.xi[i + 3] * std::sqrt(a.K_E[i + 3] / a.k_M[i + 3]);
      rc.inverse_k_M_linear[i] = 1 / a.k_M[i];
      rc.inverse_k_M_angular[i] = 1 / a.k_M[i + 3];
    }
  }
  auto& s = c.supervisor;
  s.following_error_limit = st.following_error_limit_rad;
  s.grasp_force_min = grasp->contact.normal_force_min_N * st.grasp_force_min_fraction;
  s.grasp_force_max = grasp->contact.normal_force_max_N * st.grasp_force_max_factor;
  s.press_force_min = grasp->contact.normal_force_min_N;
  s.press_force_max = s.grasp_force_max;  // enough to hold, not more than the safety band allows
  const double force_margin = st.table_force_margin_fraction * grasp->contact.normal_force_max_N;
  s.planned_force_min = grasp->contact.normal_force_min_N - force_margin;
  s.planned_force_max = grasp->contact.normal_force_max_N + force_margin;
  s.ft_force_range = st.ft_force_range_N;
  s.ft_moment_range = st.ft_moment_range_N_m;
  s.ft_stale_cycles = st.ft_stale_cycles;
  s.drive_timeout_cycles = st.drive_timeout_cycles;
  s.enable_timeout_cycles = st.enable_timeout_cycles;
  s.press_settle_cycles = st.press_settle_cycles;
  s.press_timeout_cycles = st.press_timeout_cycles;
  s.hold_torque_shift = st.hold_torque_shift;
  s.singular_pivot_min = st.singular_pivot_min;
  // The grasp-force regulation: ω_I Δt / k₁ (k₁ bounds the series stiffness of admittance and pad
  // from above, so the loop's true bandwidth is at most the configured one).
  const scenario::GraspControlSettings& gc = grasp->grasp_control;
  const bool regulated = st.grasp_control_law.value_or(gc.law) == scenario::GraspControlLaw::regulated;
  const double dt = grasp->planner.period_s;
  c.grasp_force.gain = regulated ? 2 * M_PI * gc.bandwidth_hz * dt / grasp->admittance.K_E[0] : 0.0;
  c.grasp_force.step_max = gc.rate_limit_m_s * dt;
  c.grasp_force.correction_max = gc.correction_limit_m;
  c.grasp_force.settle_tolerance = regulated ? gc.settle_tolerance_N : st.ft_force_range_N;
  c.grasp_force.settle_filter = 1 - std::exp(-2 * M_PI * st.settle_filter_hz * dt);
  c.grasp_force.penetration_profile = regulated;
  c.period = grasp->planner.period_s;
  c.period_us = static_cast<std::uint32_t>(std::lround(grasp->planner.period_s * 1e6));
  c.model_hash = scenario.model_hash();
  return c;
}

control::ControllerConfig<control::FixedControl> fixed_config(
    const control::ControllerConfig<control::DoubleControl>& d) {
  using P = control::FixedControl;
  using Q = P::Model;
  control::ControllerConfig<P> c{};
  for (int r = 0; r < control::kRobots; ++r) {
    const auto& a = d.robots[r];
    auto& b = c.robots[r];
    b.chain = robot::to_fixed_chain(a.chain);
    b.gravity = from_double_v<Q::LinearAcceleration>(a.gravity);
    for (int j = 0; j < 6; ++j) {
      b.inverse_gear[j] = from_double<P::InverseGear>(a.inverse_gear[j]);
      b.motor_torque_limit[j] = from_double<P::Hal::MotorTorque>(a.motor_torque_limit[j]);
      b.kp[j] = from_double<P::PositionGain>(a.kp[j]);
      b.kd[j] = from_double<P::VelocityGain>(a.kd[j]);
      b.gear_deflection_max[j] = from_double<Q::Angle>(a.gear_deflection_max[j]);
      b.q_min[j] = from_double<Q::Angle>(a.q_min[j]);
      b.q_max[j] = from_double<Q::Angle>(a.q_max[j]);
      b.qd_max[j] = from_double<Q::AngularVelocity>(a.qd_max[j]);
      b.qdd_max[j] = from_double<Q::AngularAcceleration>(a.qdd_max[j]);
    }
    b.tool_reach = from_double<Q::Length>(a.tool_reach);
    b.tool_speed_max = from_double<Q::LinearVelocity>(a.tool_speed_max);
    b.tool_acceleration_max = from_double<Q::LinearAcceleration>(a.tool_acceleration_max);
    b.tool_angular_speed_max = from_double<Q::AngularVelocity>(a.tool_angular_speed_max);
    b.tool_angular_acceleration_max = from_double<Q::AngularAcceleration>(a.tool_angular_acceleration_max);
    b.sensor_rotation = from_double_m<Q::Real>(a.sensor_rotation);
    b.sensor_origin = from_double_v<Q::Length>(a.sensor_origin);
    b.stiffness_linear = from_double_v<P::LinearStiffness>(a.stiffness_linear);
    b.stiffness_angular = from_double_v<P::AngularStiffness>(a.stiffness_angular);
    b.damping_gain_linear = from_double_v<P::DampingGainLinear>(a.damping_gain_linear);
    b.damping_gain_angular = from_double_v<P::DampingGainAngular>(a.damping_gain_angular);
    b.inverse_k_M_linear = from_double_v<Q::Ratio>(a.inverse_k_M_linear);
    b.inverse_k_M_angular = from_double_v<Q::Ratio>(a.inverse_k_M_angular);
    b.lead_gear_deflection = a.lead_gear_deflection;
  }
  c.grasp_force.gain = from_double<P::ForceCorrectionGain>(d.grasp_force.gain);
  c.grasp_force.step_max = from_double<Q::Length>(d.grasp_force.step_max);
  c.grasp_force.correction_max = from_double<Q::Length>(d.grasp_force.correction_max);
  c.grasp_force.settle_tolerance = from_double<Q::Force>(d.grasp_force.settle_tolerance);
  c.grasp_force.settle_filter = from_double<Q::Real>(d.grasp_force.settle_filter);
  c.grasp_force.penetration_profile = d.grasp_force.penetration_profile;
  const auto& s = d.supervisor;
  auto& t = c.supervisor;
  t.following_error_limit = from_double<Q::Angle>(s.following_error_limit);
  t.grasp_force_min = from_double<Q::Force>(s.grasp_force_min);
  t.grasp_force_max = from_double<Q::Force>(s.grasp_force_max);
  t.press_force_min = from_double<Q::Force>(s.press_force_min);
  t.press_force_max = from_double<Q::Force>(s.press_force_max);
  t.planned_force_min = from_double<Q::Force>(s.planned_force_min);
  t.planned_force_max = from_double<Q::Force>(s.planned_force_max);
  t.ft_force_range = from_double<Q::Force>(s.ft_force_range);
  t.ft_moment_range = from_double<Q::Torque>(s.ft_moment_range);
  t.ft_stale_cycles = s.ft_stale_cycles;
  t.drive_timeout_cycles = s.drive_timeout_cycles;
  t.enable_timeout_cycles = s.enable_timeout_cycles;
  t.press_settle_cycles = s.press_settle_cycles;
  t.press_timeout_cycles = s.press_timeout_cycles;
  t.hold_torque_shift = s.hold_torque_shift;
  t.singular_pivot_min = from_double<Q::Real>(s.singular_pivot_min);
  c.period = from_double<P::Seconds>(d.period);
  c.period_us = d.period_us;
  c.model_hash = d.model_hash;
  return c;
}

}  // namespace cograsp::control_setup
