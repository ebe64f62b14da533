// The task-space mass matrix Λ = J^-T M J^-1 of eq. (5), collocated at the tool, for a
// non-redundant (6-joint) chain.
#pragma once

#include "firmware/model/jacobian.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/num/lu_solve.hpp"

namespace cograsp::model {

// J as a plain 6x6 matrix (rows vx vy vz wx wy wz). Needs one representation for lengths and
// dimensionless entries; a fixed-point caller scales the linear rows first.
template <class T, class Q>
constexpr num::Matrix<T, 6, 6> jacobian_matrix(const Jacobian<Q, 6>& J) {
  num::Matrix<T, 6, 6> m{};
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 3; ++r) {
      m(r, j) = J.linear[j][r];
      m(r + 3, j) = J.angular[j][r];
    }
  return m;
}

// Λ from J and M (both at the same q). Returns the smallest pivot of the solve with J as a
// measure of how close q is to a singularity.
template <class T>
constexpr T task_space_mass_matrix(const num::Matrix<T, 6, 6>& J, const JointMatrix<T, 6>& M,
                                   num::Matrix<T, 6, 6>& Lambda) {
  num::Matrix<T, 6, 6> Jinv = num::identity<T, 6>();
  const T pivot_min = num::lu_solve(J, Jinv).pivot_min;
  // Λ = X^T M X with X = J^-1.
  num::Matrix<T, 6, 6> MX = num::Matrix<T, 6, 6>::zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) MX(i, j) = MX(i, j) + num::narrow<T>(M[i][k] * Jinv(k, j));
  Lambda = num::Matrix<T, 6, 6>::zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) Lambda(i, j) = Lambda(i, j) + num::narrow<T>(Jinv(k, i) * MX(k, j));
  return pivot_min;
}

}  // namespace cograsp::model
