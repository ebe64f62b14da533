// The task-space admittance of one robot, eqs. (6)–(10) with M_E from (38): from the table's desired
// motion and the measured wrench, the compliant joint acceleration q''_c, integrated to q'_c and q_c.
//
// M_E = diag(k_M) diag Λ_E (a factor per contact-frame axis) is a gain schedule along the plan: the
// table carries σ = 1/√diag Λ_E(q_d) (the compiler computes it from the model where doubles are
// cheap), so the cycle needs neither M(q) nor Λ, and no root or division: with m_i = k_M,i / σ_i²
// and d_i = 2 ξ_i √(k_i m_i),
//   u_i = (d_i Δv_i + k_i Δz_i - h_i) / m_i = (2 ξ_i √k_i / √k_M,i) σ_i Δv_i + (σ_i² / k_M,i)(k_i Δz_i - h_i).
// Λ_E at q_d instead of q_c: the two differ by the compliant deviation (millimetres), Λ_E by far less
// than its own change along the path.
//
// The gains are diagonal in the contact frame (k_1 along the contact normal: Δx = f_N / k_1), so
// the errors and the wrench are taken into contact-frame coordinates, the admittance is applied
// there, and its acceleration is turned back into the base frame. That is (6) in base coordinates
// with the gain matrices R K_E Rᵀ, R D_E Rᵀ, R M_E Rᵀ of the moving contact frame.
#pragma once

#include "firmware/control/controller_config.hpp"
#include "firmware/model/jacobian.hpp"
#include "firmware/model/task_space.hpp"
#include "tables/reader/reference.hpp"

namespace cograsp::control {

template <class P>
struct AdmittanceState {
  using Q = typename P::Model;
  model::JointVector<typename Q::Angle, kJoints> q_c;
  model::JointVector<typename Q::AngularVelocity, kJoints> dq_c;
};

// Everything one admittance step computes that the rest of the cycle (position loop, supervisor,
// logging) uses again.
template <class P>
struct AdmittanceResult {
  using Q = typename P::Model;
  model::ChainKinematics<Q, kJoints> kinematics;  // at q_c
  model::JointVector<typename Q::AngularAcceleration, kJoints> ddq_c;
  num::Vec3<typename Q::Length> position_error;  // Δr in the contact frame
  num::Vec3<typename Q::Real> rotation_error;    // log(R_d Rᵀ) in the contact frame
  // 1/m_i and d_i/m_i of (6) in this cycle (eq. 38 via the table's σ): rows 1-3 and 4-6.
  num::Vec3<typename P::InverseMassLinear> inverse_mass_linear;
  num::Vec3<typename P::InverseMassAngular> inverse_mass_angular;
  num::Vec3<typename P::DampingRate> damping_rate_linear;
  num::Vec3<typename P::DampingRate> damping_rate_angular;
  typename P::JacobianEntry pivot_min;  // of J(q_c): near zero at a singularity
};

namespace detail {

// log(E) of a rotation close to the identity: θ/sin θ · vee((E - Eᵀ)/2), with θ/sin θ by its series
// in s² = sin² θ (1 + s²/6 + 3 s⁴/40, relative error below 1e-3 up to θ = 30°). No branch, no
// inverse trigonometry; larger errors trip the supervisor's following-error limit first.
template <class Q>
constexpr num::Vec3<typename Q::Real> rotation_log(const num::Mat3<typename Q::Real>& E) {
  using Real = typename Q::Real;
  const num::Vec3<Real> w{num::half(E.m[2][1] - E.m[1][2]), num::half(E.m[0][2] - E.m[2][0]),
                          num::half(E.m[1][0] - E.m[0][1])};
  const Real s2 = num::narrow<Real>(num::dot(w, w));
  const Real c1 = num::narrow<Real>(s2 * num::narrow<Real>(s2 * num::constant<Real>(3.0 / 40.0)));
  const Real factor = num::one<Real>() + num::narrow<Real>(s2 * num::constant<Real>(1.0 / 6.0)) + c1;
  return num::narrow_v<Real>(num::scale(factor, w));
}

}  // namespace detail

// One step of (10) for one robot. h is the wrench the tool exerts on the object, contact frame,
// moment about the contact point (the measured one, bias removed); δ deepens the virtual penetration
// along the contact normal (grasp_force.hpp): the normal's stiffness term is k₁ (Δz_x − δ).
template <class P>
constexpr void admittance_step(const RobotConfig<P>& c, const tables::RobotReferenceT<typename P::Model>& ref,
                               const AdmittanceState<P>& s, const model::ToolWrench<typename P::Model>& h,
                               typename P::Model::Length penetration_correction, AdmittanceResult<P>& out) {
  using Q = typename P::Model;
  using Real = typename Q::Real;
  using Length = typename Q::Length;
  using LinVel = typename Q::LinearVelocity;
  using AngVel = typename Q::AngularVelocity;
  using LinAcc = typename Q::LinearAcceleration;
  using AngAcc = typename Q::AngularAcceleration;
  using Force = typename Q::Force;
  using Torque = typename Q::Torque;
  using JE = typename P::JacobianEntry;

  // Kinematics at the compliant configuration.
  model::forward_kinematics(c.chain, s.q_c, out.kinematics);
  const auto& k = out.kinematics;
  const num::Mat3<Real>& R = k.tool.rotation;
  model::Jacobian<Q, kJoints> J{};
  model::jacobian(c.chain, k, J);
  num::Vec3<LinVel> v = num::Vec3<LinVel>::zero();
  num::Vec3<AngVel> w = num::Vec3<AngVel>::zero();
  for (int j = 0; j < kJoints; ++j) {
    v += num::narrow_v<LinVel>(num::scale(s.dq_c[j], J.linear[j]));
    w += num::narrow_v<AngVel>(num::scale(s.dq_c[j], J.angular[j]));
  }
  const model::ToolAcceleration<Q> jdqd = model::jdot_qdot(k, J.angular, s.dq_c);

  // Δz_E, ΔV_E in contact-frame coordinates.
  out.position_error = num::narrow_v<Length>(num::transpose_times(R, ref.position - k.tool.origin));
  const num::Vec3<Real> rot_base = detail::rotation_log<Q>(num::mul<Real>(ref.rotation, num::transpose(R)));
  out.rotation_error = num::narrow_v<Real>(num::transpose_times(R, rot_base));
  // ΔV is the rate of the contact-frame error, d/dt Rᵀ Δr = Rᵀ (Δṙ - ω × Δr). The desired point sits
  // the virtual penetration Δx inside the face and turns with the contact frame, so while the object
  // turns the base-frame difference Δṙ alone is ω Δx with no error in the frame: a drag D ω Δx
  // (about 40 N at the moderate plan's turn) that turned the box against both pads and squeezed them.
  const num::Vec3<LinVel> turn = num::narrow_v<LinVel>(num::cross(w, ref.position - k.tool.origin));
  const num::Vec3<LinVel> dv = num::narrow_v<LinVel>(num::transpose_times(R, ref.velocity - v - turn));
  const num::Vec3<AngVel> dw = num::narrow_v<AngVel>(num::transpose_times(R, ref.angular_velocity - w));

  // u = M_E^-1 (D_E ΔV + K_E Δz - h) in the contact frame, from σ (see the top of this file).
  num::Vec3<LinAcc> u_lin{};
  num::Vec3<AngAcc> u_ang{};
  const num::Vec3<Length> stiffness_error{out.position_error[0] - penetration_correction, out.position_error[1],
                                          out.position_error[2]};
  for (int i = 0; i < 3; ++i) {
    const auto s_lin = ref.inverse_root_mass[i], s_ang = ref.inverse_root_inertia[i];
    out.damping_rate_linear[i] = num::narrow<typename P::DampingRate>(c.damping_gain_linear[i] * s_lin);
    out.damping_rate_angular[i] = num::narrow<typename P::DampingRate>(c.damping_gain_angular[i] * s_ang);
    out.inverse_mass_linear[i] = num::narrow<typename P::InverseMassLinear>(
        c.inverse_k_M_linear[i] * num::narrow<typename P::InverseMassLinear>(s_lin * s_lin));
    out.inverse_mass_angular[i] = num::narrow<typename P::InverseMassAngular>(
        c.inverse_k_M_angular[i] * num::narrow<typename P::InverseMassAngular>(s_ang * s_ang));
    const Force f = num::narrow<Force>(c.stiffness_linear[i] * stiffness_error[i]) - h.force[i];
    const Torque m = num::narrow<Torque>(c.stiffness_angular[i] * out.rotation_error[i]) - h.moment[i];
    u_lin[i] =
        num::narrow<LinAcc>(out.damping_rate_linear[i] * dv[i]) + num::narrow<LinAcc>(out.inverse_mass_linear[i] * f);
    u_ang[i] =
        num::narrow<AngAcc>(out.damping_rate_angular[i] * dw[i]) + num::narrow<AngAcc>(out.inverse_mass_angular[i] * m);
  }

  // Back to the base frame, plus the desired acceleration, minus J'q'_c: the task-space acceleration
  // of (10); q''_c solves J q''_c = a (in J's format: ±1024 rad/s², 4.8e-7 rad/s²).
  const num::Vec3<LinAcc> a_lin = num::narrow_v<LinAcc>(R * u_lin) + ref.acceleration - jdqd.linear;
  const num::Vec3<AngAcc> a_ang = num::narrow_v<AngAcc>(R * u_ang) + ref.angular_acceleration - jdqd.angular;
  num::Matrix<JE, 6, 1> a{};
  for (int i = 0; i < 3; ++i) a(i, 0) = num::narrow<JE>(a_lin[i]), a(i + 3, 0) = num::narrow<JE>(a_ang[i]);
  out.pivot_min = model::solve_jacobian(model::jacobian_matrix<JE>(J), a);
  for (int j = 0; j < kJoints; ++j) out.ddq_c[j] = num::narrow<AngAcc>(a(j, 0));
}

// Semi-implicit Euler: q'_c += q''_c dt, then q_c += q'_c dt.
template <class P>
constexpr void integrate(AdmittanceState<P>& s,
                         const model::JointVector<typename P::Model::AngularAcceleration, kJoints>& ddq,
                         typename P::Seconds dt) {
  using Q = typename P::Model;
  for (int j = 0; j < kJoints; ++j) {
    s.dq_c[j] += num::narrow<typename Q::AngularVelocity>(ddq[j] * dt);
    s.q_c[j] += num::narrow<typename Q::Angle>(s.dq_c[j] * dt);
  }
}

}  // namespace cograsp::control
