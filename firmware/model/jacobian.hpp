// The geometric Jacobian of the tool frame and the drift term J̇q̇ (both in the base frame, reference
// point at the tool origin, rows vx vy vz wx wy wz), from the chain's forward kinematics.
#pragma once

#include "firmware/model/kinematics.hpp"

namespace cograsp::model {

// Columns of J: linear part z_i x (r_tool - r_i) and angular part z_i, z_i the axis of joint i.
template <class Q, int N>
struct Jacobian {
  Array<num::Vec3<typename Q::Length>, N> linear;  // m/rad
  Array<num::Vec3<typename Q::Real>, N> angular;   // rad/rad
};

// The tool's classical acceleration (of its origin) and angular acceleration.
template <class Q>
struct ToolAcceleration {
  num::Vec3<typename Q::LinearAcceleration> linear;
  num::Vec3<typename Q::AngularAcceleration> angular;
};

// The axis of joint i in the base frame.
template <class Q, int N>
constexpr num::Vec3<typename Q::Real> joint_axis(const Chain<Q, N>& chain, const ChainKinematics<Q, N>& k, int i) {
  return num::narrow_v<typename Q::Real>(k.frame[i].rotation * chain.joints[i].axis);
}

template <class Q, int N>
constexpr void jacobian(const Chain<Q, N>& chain, const ChainKinematics<Q, N>& k, Jacobian<Q, N>& J) {
  using Length = typename Q::Length;
  for (int i = 0; i < N; ++i) {
    const auto z = joint_axis(chain, k, i);
    J.angular[i] = z;
    J.linear[i] = num::narrow_v<Length>(num::cross(z, k.tool.origin - k.frame[i].origin));
  }
}

// J̇(q, q̇) q̇: the tool's acceleration when q̈ = 0, by forward recursion in the base frame, given the
// joint axes in the base frame (J's angular columns, when J is at hand).
template <class Q, int N>
constexpr ToolAcceleration<Q> jdot_qdot(const ChainKinematics<Q, N>& k, const Array<num::Vec3<typename Q::Real>, N>& z,
                                        const JointVector<typename Q::AngularVelocity, N>& qd) {
  using AngVel = typename Q::AngularVelocity;
  using AngAcc = typename Q::AngularAcceleration;
  using LinVel = typename Q::LinearVelocity;
  using LinAcc = typename Q::LinearAcceleration;
  using Length = typename Q::Length;

  // Acceleration of the point at offset r from a frame origin moving with (a, w, dw).
  auto point_acceleration = [](const num::Vec3<LinAcc>& a, const num::Vec3<AngVel>& w, const num::Vec3<AngAcc>& dw,
                               const num::Vec3<Length>& r) {
    const num::Vec3<LinVel> wr = num::narrow_v<LinVel>(num::cross(w, r));
    return a + num::narrow_v<LinAcc>(num::cross(dw, r)) + num::narrow_v<LinAcc>(num::cross(w, wr));
  };

  num::Vec3<AngVel> w = num::Vec3<AngVel>::zero();
  num::Vec3<AngAcc> dw = num::Vec3<AngAcc>::zero();
  num::Vec3<LinAcc> a = num::Vec3<LinAcc>::zero();
  for (int i = 0; i < N; ++i) {
    if (i > 0) a = point_acceleration(a, w, dw, k.frame[i].origin - k.frame[i - 1].origin);
    const num::Vec3<AngVel> zqd = num::narrow_v<AngVel>(num::scale(qd[i], z[i]));
    dw += num::narrow_v<AngAcc>(num::cross(w, zqd));
    w += zqd;
  }
  return {point_acceleration(a, w, dw, k.tool.origin - k.frame[N - 1].origin), dw};
}

template <class Q, int N>
constexpr ToolAcceleration<Q> jdot_qdot(const Chain<Q, N>& chain, const ChainKinematics<Q, N>& k,
                                        const JointVector<typename Q::AngularVelocity, N>& qd) {
  Array<num::Vec3<typename Q::Real>, N> z{};
  for (int i = 0; i < N; ++i) z[i] = joint_axis(chain, k, i);
  return jdot_qdot(k, z, qd);
}

}  // namespace cograsp::model
