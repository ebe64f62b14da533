// Forward kinematics of a chain: every link frame and the tool frame, relative to the chain's base.
#pragma once

#include "firmware/model/chain.hpp"

namespace cograsp::model {

// Rotation by angle q about the unit axis a, given sin q and cos q (Rodrigues' formula):
// R = cos q I + sin q [a]x + (1 - cos q) a a^T, arranged so that no partial sum leaves [-1, 1]
// (1 - cos q alone reaches 2, which a fixed-point rotation format need not hold):
// diagonal c (1 - a_i^2) + a_i^2, off-diagonal (a_i a_j - c a_i a_j) ± s a_k.
template <class Real>
constexpr num::Mat3<Real> axis_rotation(const num::Vec3<Real>& a, const num::SinCos<Real>& sc) {
  const Real c = sc.cos;
  const Real s = sc.sin;
  const Real one = num::one<Real>();
  const Real xx = num::narrow<Real>(a.x * a.x);
  const Real yy = num::narrow<Real>(a.y * a.y);
  const Real zz = num::narrow<Real>(a.z * a.z);
  const Real xy = num::narrow<Real>(a.x * a.y);
  const Real xz = num::narrow<Real>(a.x * a.z);
  const Real yz = num::narrow<Real>(a.y * a.z);
  const Real vxy = xy - num::narrow<Real>(c * xy);  // (1 - c) a_x a_y
  const Real vxz = xz - num::narrow<Real>(c * xz);
  const Real vyz = yz - num::narrow<Real>(c * yz);
  const Real sx = num::narrow<Real>(s * a.x);
  const Real sy = num::narrow<Real>(s * a.y);
  const Real sz = num::narrow<Real>(s * a.z);
  return {{{num::narrow<Real>(c * (one - xx)) + xx, vxy - sz, vxz + sy},
           {vxy + sz, num::narrow<Real>(c * (one - yy)) + yy, vyz - sx},
           {vxz - sy, vyz + sx, num::narrow<Real>(c * (one - zz)) + zz}}};
}

// a ∘ b: the pose b (given in frame a) expressed in a's reference frame.
template <class Q>
constexpr Pose<Q> compose(const Pose<Q>& a, const Pose<Q>& b) {
  using Real = typename Q::Real;
  using Length = typename Q::Length;
  return {num::mul<Real>(a.rotation, b.rotation), a.origin + num::narrow_v<Length>(a.rotation * b.origin)};
}

// R_j R(±e_k, q): the turn about a principal axis leaves column k of R_j and mixes the other two
// (columns a, b = k+1, k+2 cyclically): 12 products where Rodrigues' formula and a full product
// take 42.
template <class Real>
constexpr num::Mat3<Real> turn_about_principal_axis(const num::Mat3<Real>& Rj, PrincipalAxis p,
                                                    const num::SinCos<Real>& sc) {
  const int a = (p.k + 1) % 3, b = (p.k + 2) % 3;
  const Real s = p.sign > 0 ? sc.sin : -sc.sin, c = sc.cos;
  num::Mat3<Real> R = Rj;
  for (int r = 0; r < 3; ++r) {
    R.m[r][a] = num::narrow<Real>(c * Rj.m[r][a] + s * Rj.m[r][b]);
    R.m[r][b] = num::narrow<Real>(c * Rj.m[r][b] - s * Rj.m[r][a]);
  }
  return R;
}

// Frame i relative to frame i-1 at the joint angles q. Which formula a joint takes depends on its
// axis only, so every cycle runs the same instructions.
template <class Q, int N>
constexpr void joint_transforms(const Chain<Q, N>& chain, const JointVector<typename Q::Angle, N>& q,
                                Array<Pose<Q>, N>& local) {
  using Real = typename Q::Real;
  for (int i = 0; i < N; ++i) {
    const JointGeometry<Q>& j = chain.joints[i];
    const num::SinCos<Real> sc = num::sin_cos<Real>(q[i]);
    const PrincipalAxis p = j.principal;
    local[i] = {
        p.k >= 0 ? turn_about_principal_axis(j.rotation, p, sc) : num::mul<Real>(j.rotation, axis_rotation(j.axis, sc)),
        j.origin};
  }
}

template <class Q, int N>
struct ChainKinematics {
  Array<Pose<Q>, N> local;  // frame i in frame i-1
  Array<Pose<Q>, N> frame;  // frame i in the base frame
  Pose<Q> tool;             // tool frame in the base frame
};

template <class Q, int N>
constexpr void forward_kinematics(const Chain<Q, N>& chain, const JointVector<typename Q::Angle, N>& q,
                                  ChainKinematics<Q, N>& out) {
  joint_transforms(chain, q, out.local);
  out.frame[0] = out.local[0];
  for (int i = 1; i < N; ++i) out.frame[i] = compose(out.frame[i - 1], out.local[i]);
  out.tool = compose(out.frame[N - 1], chain.tool);
}

}  // namespace cograsp::model
