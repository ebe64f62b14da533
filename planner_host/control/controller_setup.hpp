// The controller's configuration made from a plan's scenario: the robots' chains and drives, the
// admittance of the scenario (K_E, ξ, k_M), position-loop gains derived from the model, and the
// supervisor's limits. The double configuration is the reference; the fixed one is it rounded into
// the firmware's formats (what a generated image configuration holds).
#pragma once

#include <optional>

#include "firmware/control/controller_config.hpp"
#include "planner_host/planner/plan_dir.hpp"

namespace cograsp::control_setup {

// Choices the scenario does not make, with their defaults.
struct ControllerSettings {
  double position_bandwidth_hz = 25;  // PD: K_P = ω² M_jj(q_0), K_D = 2 ω M_jj(q_0), ω = 2π f
  double following_error_limit_rad = 0.05;
  double grasp_force_min_fraction = 0.25;  // safety band: f_min · this …
  double grasp_force_max_factor = 2.0;     // … to f_max · this
  double ft_force_range_N = 400;           // assumed sensor ranges (JR3 class)
  double ft_moment_range_N_m = 40;
  unsigned ft_stale_cycles = 3;
  unsigned drive_timeout_cycles = 3;
  unsigned enable_timeout_cycles = 2500;  // 1 s
  unsigned press_settle_cycles = 250;     // 0.1 s
  unsigned press_timeout_cycles = 12500;  // 5 s
  int hold_torque_shift = 1;              // half the drive limit when holding after a fault
  double singular_pivot_min = 0.01;
  // The table's envelope (table_envelope.hpp): joint ranges widened by this much, velocity and
  // acceleration limits scaled by this factor, the planned force band widened by this fraction.
  double table_range_margin_rad = 0.01;
  double table_limit_factor = 1.05;
  double table_force_margin_fraction = 0.05;
  std::optional<scenario::GraspControlLaw> grasp_control_law;  // instead of the scenario's
  // Lead the motors by the gears' deflection (drive files' gear stiffness); off for a robot taken
  // as rigid (the SIL's ideal plant).
  bool gear_deflection = true;
  double settle_filter_hz = 10;  // the press's force error low-passed: below a real arm's contact ringing
};

control::ControllerConfig<control::DoubleControl> double_config(const planner::PlanScenario& scenario,
                                                                const ControllerSettings& settings = {});
control::ControllerConfig<control::FixedControl> fixed_config(
    const control::ControllerConfig<control::DoubleControl>& config);

}  // namespace cograsp::control_setup
