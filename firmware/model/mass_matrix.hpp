// The joint-space mass matrix M(q) of eq. (1) by the composite rigid body algorithm, with the drives'
// reflected rotor inertia on the diagonal.
//
// Each composite body (links i..N) is kept in frame i about that frame's origin, as mass m, first
// moment h = m c and rotational inertia Θ_O, so that no large term is ever formed and cancelled again
// (which matters for the fixed-point instantiation near the wrist).
#pragma once

#include "firmware/model/kinematics.hpp"

namespace cograsp::model {

template <class T, int N>
using JointMatrix = Array<Array<T, N>, N>;

namespace detail {

// S(a, b) = (a . b) I - a b^T, the inertia-like term of a point mass: Θ_O = Θ_S + m S(c, c).
template <class Out, class A, class B>
constexpr num::Mat3<Out> point_inertia(const num::Vec3<A>& a, const num::Vec3<B>& b) {
  const Out ab = num::narrow<Out>(num::dot(a, b));
  num::Mat3<Out> s{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.m[i][j] = (i == j ? ab : num::zero<Out>()) - num::narrow<Out>(a[i] * b[j]);
  return s;
}

}  // namespace detail

template <class Q, int N>
constexpr void mass_matrix(const Chain<Q, N>& chain, const Array<Pose<Q>, N>& local,
                           JointMatrix<typename Q::Inertia, N>& Mq) {
  using Real = typename Q::Real;
  using Mass = typename Q::Mass;
  using MassMoment = typename Q::MassMoment;
  using Inertia = typename Q::Inertia;

  Array<Mass, N> m{};
  Array<num::Vec3<MassMoment>, N> h{};
  Array<num::Mat3<Inertia>, N> Theta{};
  for (int i = 0; i < N; ++i) {
    const BodyInertia<Q>& b = chain.bodies[i];
    m[i] = b.mass;
    h[i] = num::narrow_v<MassMoment>(num::scale(b.mass, b.com));
    Theta[i] = b.inertia_com + detail::point_inertia<Inertia>(h[i], b.com);
  }
  // Fold composite i into its parent: with u = R h and v = u + m p (h' = h_parent + v),
  // Θ' = R Θ R^T + S(u, p) + S(p, u) + m S(p, p) = R Θ R^T + (u·p + v·p) I − v p^T − p u^T, symmetric:
  // the upper triangle is formed and mirrored.
  for (int i = N - 1; i > 0; --i) {
    const num::Mat3<Real>& R = local[i].rotation;
    const auto& p = local[i].origin;
    const num::Vec3<MassMoment> u = num::narrow_v<MassMoment>(R * h[i]);
    const num::Vec3<MassMoment> v = u + num::narrow_v<MassMoment>(num::scale(m[i], p));
    const num::Mat3<Inertia> RTheta = num::mul<Inertia>(R, Theta[i]);
    const Inertia trace_term = num::narrow<Inertia>(num::dot(u, p)) + num::narrow<Inertia>(num::dot(v, p));
    num::Mat3<Inertia>& T = Theta[i - 1];
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) {
        const Inertia rotated =
            num::narrow<Inertia>(RTheta.m[a][0] * R.m[b][0] + RTheta.m[a][1] * R.m[b][1] + RTheta.m[a][2] * R.m[b][2]);
        T.m[a][b] = T.m[a][b] + rotated + (a == b ? trace_term : num::zero<Inertia>()) -
                    num::narrow<Inertia>(v[a] * p[b]) - num::narrow<Inertia>(p[a] * u[b]);
        T.m[b][a] = T.m[a][b];
      }
    h[i - 1] = h[i - 1] + v;
    m[i - 1] = m[i - 1] + m[i];
  }
  // Column i: the wrench (f, n) that accelerates composite i at unit q̈_i, carried down the chain.
  for (int i = 0; i < N; ++i) {
    const auto& axis = chain.joints[i].axis;
    num::Vec3<MassMoment> f = num::narrow_v<MassMoment>(num::cross(axis, h[i]));
    num::Vec3<Inertia> n = num::narrow_v<Inertia>(Theta[i] * axis);
    Mq[i][i] = num::narrow<Inertia>(num::dot(axis, n)) + chain.drives[i].rotor_inertia;
    for (int j = i - 1; j >= 0; --j) {
      const Pose<Q>& T = local[j + 1];
      f = num::narrow_v<MassMoment>(T.rotation * f);
      n = num::narrow_v<Inertia>(T.rotation * n) + num::narrow_v<Inertia>(num::cross(T.origin, f));
      Mq[j][i] = num::narrow<Inertia>(num::dot(chain.joints[j].axis, n));
      Mq[i][j] = Mq[j][i];
    }
  }
}

}  // namespace cograsp::model
