// Test helpers that evaluate the generic model on a 6-joint double chain in one call each.
#pragma once

#include "firmware/model/jacobian.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/model/rnea.hpp"
#include "firmware/model/task_space.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::test {

using Mat6 = model::JointMatrix<double, 6>;
using V3 = num::Vec3<double>;

inline model::ChainKinematics<Q, 6> fk(const Chain6& c, const Vec6& q) {
  model::ChainKinematics<Q, 6> k{};
  model::forward_kinematics(c, q, k);
  return k;
}

inline model::Jacobian<Q, 6> jac(const Chain6& c, const Vec6& q) {
  model::Jacobian<Q, 6> J{};
  model::jacobian(c, fk(c, q), J);
  return J;
}

inline Mat6 mass(const Chain6& c, const Vec6& q) {
  Mat6 M{};
  model::mass_matrix(c, fk(c, q).local, M);
  return M;
}

inline Vec6 rnea(const Chain6& c, const Vec6& q, const Vec6& qd, const Vec6& qdd, V3 gravity = {0, 0, -9.81},
                 model::ToolWrench<Q> wrench = {V3::zero(), V3::zero()}) {
  Vec6 tau{};
  model::rnea(c, model::RneaInput<Q, 6>{q, qd, qdd, gravity, wrench}, tau);
  return tau;
}

// (J q̇) as a 6-vector, rows vx vy vz wx wy wz.
inline Vec6 twist(const model::Jacobian<Q, 6>& J, const Vec6& qd) {
  Vec6 v{};
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 3; ++r) {
      v[r] += J.linear[j][r] * qd[j];
      v[r + 3] += J.angular[j][r] * qd[j];
    }
  return v;
}

inline Vec6 add_scaled(const Vec6& a, double s, const Vec6& b) {
  Vec6 r{};
  for (int i = 0; i < 6; ++i) r[i] = a[i] + s * b[i];
  return r;
}

}  // namespace cograsp::test
