#include "planner_host/task/contact_loop.hpp"

#include <cmath>
#include <complex>

#include <unsupported/Eigen/MatrixFunctions>

#include "firmware/model/jacobian.hpp"
#include "firmware/model/kinematics.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::task {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr int kPlantStates = 30;  // q, q', θ, θ', τ_a
// The closed loop's state: the plant, the admittance's pose error e and its rate v, the command on
// its way to the drives, the regulation's δ, the F/T filter's wrench.
constexpr int kE = kPlantStates, kV = kE + 6, kCommand = kV + 6, kDelta = kCommand + 6, kFilter = kDelta + 1,
              kLoopStates = kFilter + 6;

Mat6 mass_matrix_at(const Chain6& chain, const std::array<double, 6>& q) {
  model::JointVector<double, 6> qv{};
  for (int j = 0; j < 6; ++j) qv[j] = q[static_cast<std::size_t>(j)];
  model::ChainKinematics<model::DoubleQuantities, 6> k{};
  model::forward_kinematics(chain, qv, k);
  model::JointMatrix<double, 6> M{};
  model::mass_matrix(chain, k.local, M);
  Mat6 out;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out(i, j) = M[i][j];
  return out;
}

// J_E = diag(Rᵀ, Rᵀ) J at the contact point: contact-frame twist per joint rate.
Mat6 contact_jacobian(const Chain6& chain, const std::array<double, 6>& q) {
  model::JointVector<double, 6> qv{};
  for (int j = 0; j < 6; ++j) qv[j] = q[static_cast<std::size_t>(j)];
  model::ChainKinematics<model::DoubleQuantities, 6> k{};
  model::forward_kinematics(chain, qv, k);
  model::Jacobian<model::DoubleQuantities, 6> J{};
  model::jacobian(chain, k, J);
  const num::Mat3<double>& R = k.tool.rotation;
  Mat6 out;
  for (int j = 0; j < 6; ++j)
    for (int a = 0; a < 3; ++a) {
      out(a, j) = R.m[0][a] * J.linear[j][0] + R.m[1][a] * J.linear[j][1] + R.m[2][a] * J.linear[j][2];
      out(a + 3, j) = R.m[0][a] * J.angular[j][0] + R.m[1][a] * J.angular[j][1] + R.m[2][a] * J.angular[j][2];
    }
  return out;
}

}  // namespace

std::array<DriveLoop, 6> elastic_drives(const scenario::RobotSetup& robot, const std::string& needed_by) {
  std::array<DriveLoop, 6> out{};
  for (int j = 0; j < 6; ++j) {
    const robot::JointDescription& joint = robot.robot.joints[static_cast<std::size_t>(j)];
    const robot::DriveData& d = joint.drive;
    if (!joint.has_drive || !(d.gear_stiffness_N_m_per_rad > 0))
      throw io::input_error(robot.robot.drive_file.empty() ? robot.robot.urdf_file : robot.robot.drive_file, 0,
                            "joints." + joint.name + ".gear_stiffness_N_m_per_rad", needed_by);
    out[static_cast<std::size_t>(j)] = {
        d.gear_stiffness_N_m_per_rad, d.gear_damping_N_m_s_per_rad,
        d.torque_bandwidth_hz > 0 ? d.torque_bandwidth_hz : robot::kDefaultTorqueBandwidthHz};
  }
  return out;
}

ContactLoop::ContactLoop(const Chain6& chain, const std::array<DriveLoop, 6>& drives, const std::array<double, 6>& q,
                         const std::array<double, 6>& q0, const ContactLoopParameters& parameters)
    : p_(parameters) {
  JE_ = contact_jacobian(chain, q);
  JE_inverse_ = JE_.inverse();
  M_ = mass_matrix_at(chain, q);  // rigid bodies and the rotors' reflected inertia, as the RNEA has it
  const Mat6 task_inertia = (JE_ * M_.inverse() * JE_.transpose()).inverse();
  for (int i = 0; i < 6; ++i) task_mass_[static_cast<std::size_t>(i)] = task_inertia(i, i);
  // The position loop's gains, made at q0 as control_setup makes them.
  const Mat6 M0 = mass_matrix_at(chain, q0);
  const double w = 2 * M_PI * p_.position_bandwidth_hz;
  KP_ = (w * w * M0.diagonal()).asDiagonal();
  KD_ = (2 * w * M0.diagonal()).asDiagonal();
  // The pad on the face: the normal's penalty spring and damper, the bristles in the face's plane.
  Eigen::Matrix<double, 6, 1> ks, cs;
  ks << p_.contact_stiffness_N_m, p_.tangential_stiffness_N_m, p_.tangential_stiffness_N_m, 0, 0, 0;
  cs << p_.contact_damping_N_s_m, p_.tangential_damping_N_s_m, p_.tangential_damping_N_s_m, 0, 0, 0;
  wrench_stiffness_ = ks.asDiagonal() * JE_;
  wrench_damping_ = cs.asDiagonal() * JE_;

  // Elastic joints (the SIL plant's model): link M_link q'' = K (θ − q) + D (θ' − q') − J_Eᵀ h,
  // rotor B θ'' = τ_a − K (θ − q) − D (θ' − q'), torque loop τ_a' = ω (τ − τ_a).
  Eigen::Matrix<double, 6, 1> rotor, K, D, bandwidth;
  for (int j = 0; j < 6; ++j) {
    const DriveLoop& d = drives[static_cast<std::size_t>(j)];
    rotor(j) = chain.drives[j].rotor_inertia;
    K(j) = d.gear_stiffness_N_m_per_rad, D(j) = d.gear_damping_N_m_s_per_rad;
    bandwidth(j) = 2 * M_PI * d.torque_bandwidth_hz;
  }
  const Mat6 link_inverse = (M_ - Mat6(rotor.asDiagonal())).inverse();
  const Mat6 rotor_inverse = rotor.cwiseInverse().asDiagonal();
  const Mat6 I = Mat6::Identity();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kPlantStates + 6, kPlantStates + 6);
  A.block<6, 6>(0, 6) = I;
  A.block<6, 6>(6, 0) = -link_inverse * (Mat6(K.asDiagonal()) + JE_.transpose() * wrench_stiffness_);
  A.block<6, 6>(6, 6) = -link_inverse * (Mat6(D.asDiagonal()) + JE_.transpose() * wrench_damping_);
  A.block<6, 6>(6, 12) = link_inverse * K.asDiagonal();
  A.block<6, 6>(6, 18) = link_inverse * D.asDiagonal();
  A.block<6, 6>(12, 18) = I;
  A.block<6, 6>(18, 0) = rotor_inverse * K.asDiagonal();
  A.block<6, 6>(18, 6) = rotor_inverse * D.asDiagonal();
  A.block<6, 6>(18, 12) = -rotor_inverse * K.asDiagonal();
  A.block<6, 6>(18, 18) = -rotor_inverse * D.asDiagonal();
  A.block<6, 6>(18, 24) = rotor_inverse;
  A.block<6, 6>(24, 24) = -Mat6(bandwidth.asDiagonal());
  A.block<6, 6>(24, kPlantStates) = bandwidth.asDiagonal();  // the command, held over the period
  const Eigen::MatrixXd E = (A * p_.period_s).exp();
  Ad_ = E.topLeftCorner(kPlantStates, kPlantStates);
  Bd_ = E.topRightCorner(kPlantStates, 6);
}

Mode mode_of(std::complex<double> s) {
  return {-s.real() / std::abs(s), std::abs(s) / (2 * M_PI)};
}

std::vector<std::complex<double>> ContactLoop::poles(const scenario::AdmittanceSettings& a) const {
  const double dt = p_.period_s;
  // Rows of each of the cycle's quantities over the loop's state (one cycle of the controller).
  using Rows = Eigen::Matrix<double, 6, kLoopStates>;
  Rows wrench = Rows::Zero();  // what the controller reads: the F/T's low-pass of the pad's wrench
  const double alpha = 1 - std::exp(-2 * M_PI * p_.ft_filter_hz * dt);
  wrench.block<6, 6>(0, 0) = alpha * wrench_stiffness_;
  wrench.block<6, 6>(0, 6) = alpha * wrench_damping_;
  wrench.block<6, 6>(0, kFilter) = (1 - alpha) * Mat6::Identity();
  // u = M_E⁻¹ (−D_E v − K_E (e − δ n) − h), m_i = k_M,i diag Λ_E, d_i = 2 ξ_i √(k_i m_i).
  Rows u = Rows::Zero();
  for (int i = 0; i < 6; ++i) {
    const double m = a.k_M[i] * task_mass_[static_cast<std::size_t>(i)];
    const double d = 2 * a.xi[i] * std::sqrt(a.K_E[i] * m);
    u(i, kV + i) = -d / m;
    u(i, kE + i) = -a.K_E[i] / m;
    u.row(i) -= wrench.row(i) / m;
  }
  u(0, kDelta) = a.K_E[0] / (a.k_M[0] * task_mass_[0]);
  Rows v = dt * u;  // v' = v + u dt, e' = e + v' dt
  v.block<6, 6>(0, kV) += Mat6::Identity();
  Rows e = dt * v;
  e.block<6, 6>(0, kE) += Mat6::Identity();
  // τ = M J_E⁻¹ u + J_Eᵀ h + K_P (J_E⁻¹ e' − θ) + K_D (J_E⁻¹ v' − θ').
  Rows torque = M_ * JE_inverse_ * u + JE_.transpose() * wrench + KP_ * JE_inverse_ * e + KD_ * JE_inverse_ * v;
  torque.block<6, 6>(0, 12) -= KP_;
  torque.block<6, 6>(0, 18) -= KD_;

  Eigen::MatrixXd loop = Eigen::MatrixXd::Zero(kLoopStates, kLoopStates);
  loop.topLeftCorner(kPlantStates, kPlantStates) = Ad_;
  if (p_.latency)
    loop.block(0, kCommand, kPlantStates, 6) = Bd_;
  else
    loop.topRows(kPlantStates) += Bd_ * torque;
  loop.block(kE, 0, 6, kLoopStates) = e;
  loop.block(kV, 0, 6, kLoopStates) = v;
  loop.block(kCommand, 0, 6, kLoopStates) = torque;
  // δ' = δ + g (f* − f), f the measured normal force (f* constant: no pole).
  const double g = 2 * M_PI * p_.regulation_bandwidth_hz * dt / a.K_E[0];
  loop(kDelta, kDelta) = 1;
  loop.row(kDelta) -= g * wrench.row(0);
  loop.block(kFilter, 0, 6, kLoopStates) = wrench;
  // Without the regulation (the paper's law) δ stays as it is: its row is the identity's, an exact
  // pole at z = 1 that no damping ratio describes, and the other poles are those of the loop without it.
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < kLoopStates; ++i)
    if (g > 0 || i != kDelta) kept.push_back(i);

  const Eigen::MatrixXd reduced = loop(kept, kept);
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(reduced, false).eigenvalues();
  std::vector<std::complex<double>> out;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    if (std::abs(z(i)) < 1e-9) continue;
    const std::complex<double> s = std::log(z(i)) / dt;
    if (s.imag() >= 0) out.push_back(s);
  }
  return out;
}

}  // namespace cograsp::task
