// The grasp's contact loop of one robot, linearised (issue 20, `admittance: auto`): the robot pressing
// its pad on a fixed face at a configuration q, with what a real drive puts between command and
// contact (each joint's link and rotor on either side of an elastic gear, a first-order torque loop,
// a cycle of latency, the F/T sensor's low-pass) and the controller in discrete time (the admittance
// (6) on all six contact-frame axes with M_E from (38), the position loop with its inverse-dynamics
// feed-forward and the measured wrench, the grasp-force regulation). Its closed-loop poles say how
// well damped the normal force is for a choice of k_M, ξ, K_E: where the SIL's realistic plant rings
// (docs/controller.md).
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "firmware/model/chain.hpp"
#include "firmware/model/quantities.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::task {

// A pole's damping ratio (< 0: unstable) and its frequency.
struct Mode {
  double damping_ratio = 0, frequency_hz = 0;
};
Mode mode_of(std::complex<double> s);

using Chain6 = model::Chain<model::DoubleQuantities, 6>;

// One joint's drive between command and link (the drive file's realistic-plant data).
struct DriveLoop {
  double gear_stiffness_N_m_per_rad = 0;
  double gear_damping_N_m_s_per_rad = 0;
  double torque_bandwidth_hz = 0;
};

// Each joint's elastic drive from the robot's drive file (a torque loop without a bandwidth gets
// robot::kDefaultTorqueBandwidthHz). Throws io::InputError naming the drive file and the joint when
// one has no gear stiffness; `needed_by` says who needs it and what to do instead.
std::array<DriveLoop, 6> elastic_drives(const scenario::RobotSetup& robot, const std::string& needed_by);

// What the loop is made of besides the robot. The defaults are the SIL's realistic plant and the
// controller's own settings (each tested against its source).
struct ContactLoopParameters {
  double period_s = 4e-4;
  bool latency = true;                  // a cycle from command to drive: the bus exchange
  double position_bandwidth_hz = 25;    // control_setup::ControllerSettings
  double regulation_bandwidth_hz = 20;  // grasp_control.bandwidth_hz; 0: the paper's law
  double ft_filter_hz = 500;            // sim::SensorSettings
  // Along the normal: the sil block's penalty contact.
  double contact_stiffness_N_m = 2e5, contact_damping_N_s_m = 400;
  // In the face's plane the pad sticks: LuGre's bristles, σ0 f_N and σ1 f_N at the grasp force.
  double tangential_stiffness_N_m = 2e6, tangential_damping_N_s_m = 2e3;
};

// The plant of one configuration, discretised once (it does not depend on the admittance).
class ContactLoop {
 public:
  // q: where the loop is linearised; q0: the configuration the position-loop gains are made at
  // (the scenario's initial_q, as control_setup does).
  ContactLoop(const Chain6& chain, const std::array<DriveLoop, 6>& drives, const std::array<double, 6>& q,
              const std::array<double, 6>& q0, const ContactLoopParameters& parameters);

  // The closed loop's poles in continuous time, s = ln(z)/Δt, those with Im s ≥ 0 (a pure delay,
  // z = 0, left out).
  std::vector<std::complex<double>> poles(const scenario::AdmittanceSettings& admittance) const;

  double task_mass_kg(int axis) const { return task_mass_[static_cast<std::size_t>(axis)]; }  // diag Λ_E

 private:
  ContactLoopParameters p_;
  Eigen::Matrix<double, 6, 6> JE_, JE_inverse_, M_, KP_, KD_, wrench_stiffness_, wrench_damping_;
  std::array<double, 6> task_mass_{};
  Eigen::MatrixXd Ad_, Bd_;  // X' = Ad X + Bd τ over one period, X = (q, q', θ, θ', τ_a)
};

}  // namespace cograsp::task
