// Recursive Newton–Euler inverse dynamics: the joint torques Q of eq. (1) that produce q̈ at (q, q̇)
// under gravity, with the tool exerting a wrench on its environment (the term J^T h_E), rotor inertia
// and viscous and Coulomb friction of the drives. Link quantities are kept in link frames.
#pragma once

#include "firmware/model/kinematics.hpp"

namespace cograsp::model {

template <class Q, int N>
struct RneaInput {
  JointVector<typename Q::Angle, N> q;
  JointVector<typename Q::AngularVelocity, N> qd;
  JointVector<typename Q::AngularAcceleration, N> qdd;
  num::Vec3<typename Q::LinearAcceleration> gravity;  // in the base frame, e.g. (0, 0, -9.81)
  ToolWrench<Q> tool_wrench;                          // exerted by the tool, tool frame
};

// Friction torque of a drive at joint velocity qd (joint side): viscous plus Coulomb, the latter zero
// at rest so that a robot held still needs exactly its gravity torque.
template <class Q>
constexpr typename Q::Torque drive_friction(const DriveParams<Q>& d, const typename Q::AngularVelocity& qd) {
  using Torque = typename Q::Torque;
  const int s = num::sign(qd);
  const Torque coulomb =
      num::select(s > 0, d.coulomb_positive, num::select(s < 0, d.coulomb_negative, num::zero<Torque>()));
  return num::narrow<Torque>(d.viscous * qd) + coulomb;
}

// With the joint transforms at q already computed (joint_transforms or forward_kinematics).
template <class Q, int N>
constexpr void rnea(const Chain<Q, N>& chain, const Array<Pose<Q>, N>& local, const RneaInput<Q, N>& in,
                    JointVector<typename Q::Torque, N>& tau) {
  using AngVel = typename Q::AngularVelocity;
  using AngAcc = typename Q::AngularAcceleration;
  using LinVel = typename Q::LinearVelocity;
  using LinAcc = typename Q::LinearAcceleration;
  using Force = typename Q::Force;
  using Torque = typename Q::Torque;
  using AngMom = typename Q::AngularMomentum;

  // Forward: velocities and accelerations of each link; the base accelerates upward by -g so that
  // gravity needs no separate term.
  Array<num::Vec3<Force>, N> F{};   // m a_c, link frame
  Array<num::Vec3<Torque>, N> M{};  // Θ ω̇ + ω x Θ ω, link frame, about the COM
  num::Vec3<AngVel> w = num::Vec3<AngVel>::zero();
  num::Vec3<AngAcc> dw = num::Vec3<AngAcc>::zero();
  num::Vec3<LinAcc> a = -in.gravity;
  for (int i = 0; i < N; ++i) {
    const auto& R = local[i].rotation;
    const auto& p = local[i].origin;
    const auto& axis = chain.joints[i].axis;
    const num::Vec3<LinVel> wp = num::narrow_v<LinVel>(num::cross(w, p));
    const num::Vec3<LinAcc> a_origin =
        a + num::narrow_v<LinAcc>(num::cross(dw, p)) + num::narrow_v<LinAcc>(num::cross(w, wp));
    a = num::narrow_v<LinAcc>(num::transpose_times(R, a_origin));
    const num::Vec3<AngVel> w_carried = num::narrow_v<AngVel>(num::transpose_times(R, w));
    const num::Vec3<AngVel> zqd = num::narrow_v<AngVel>(num::scale(in.qd[i], axis));
    dw = num::narrow_v<AngAcc>(num::transpose_times(R, dw)) + num::narrow_v<AngAcc>(num::cross(w_carried, zqd)) +
         num::narrow_v<AngAcc>(num::scale(in.qdd[i], axis));
    w = w_carried + zqd;

    const BodyInertia<Q>& b = chain.bodies[i];
    const num::Vec3<LinVel> wc = num::narrow_v<LinVel>(num::cross(w, b.com));
    const num::Vec3<LinAcc> a_com =
        a + num::narrow_v<LinAcc>(num::cross(dw, b.com)) + num::narrow_v<LinAcc>(num::cross(w, wc));
    F[i] = num::narrow_v<Force>(num::scale(b.mass, a_com));
    const num::Vec3<AngMom> L = num::narrow_v<AngMom>(b.inertia_com * w);
    M[i] = num::narrow_v<Torque>(b.inertia_com * dw) + num::narrow_v<Torque>(num::cross(w, L));
  }

  // Backward: (f, n) is what link i exerts on its successor (the next link, or the environment
  // through the tool), in the successor's frame, moment about the successor's origin.
  num::Vec3<Force> f = in.tool_wrench.force;
  num::Vec3<Torque> n = in.tool_wrench.moment;
  for (int i = N - 1; i >= 0; --i) {
    const Pose<Q>& next = (i == N - 1) ? chain.tool : local[i + 1];
    const num::Vec3<Force> f_next = num::narrow_v<Force>(next.rotation * f);
    const num::Vec3<Torque> n_next = num::narrow_v<Torque>(next.rotation * n);
    n = M[i] + num::narrow_v<Torque>(num::cross(chain.bodies[i].com, F[i])) + n_next +
        num::narrow_v<Torque>(num::cross(next.origin, f_next));
    f = F[i] + f_next;
    const DriveParams<Q>& d = chain.drives[i];
    tau[i] = num::narrow<Torque>(num::dot(chain.joints[i].axis, n)) + num::narrow<Torque>(d.rotor_inertia * in.qdd[i]) +
             drive_friction(d, in.qd[i]);
  }
}

// The bias forces g(q̇, q) of eq. (1): everything but M q̈ (Coriolis, centrifugal, gravity, friction
// and the tool wrench), i.e. RNEA at q̈ = 0.
template <class Q, int N>
constexpr void bias_forces(const Chain<Q, N>& chain, const Array<Pose<Q>, N>& local, RneaInput<Q, N> in,
                           JointVector<typename Q::Torque, N>& bias) {
  in.qdd.fill(num::zero<typename Q::AngularAcceleration>());
  rnea(chain, local, in, bias);
}

template <class Q, int N>
constexpr void rnea(const Chain<Q, N>& chain, const RneaInput<Q, N>& in, JointVector<typename Q::Torque, N>& tau) {
  Array<Pose<Q>, N> local{};
  joint_transforms(chain, in.q, local);
  rnea(chain, local, in, tau);
}

}  // namespace cograsp::model
