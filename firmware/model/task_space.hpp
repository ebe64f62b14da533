// The task-space mass matrix Λ = J^-T M J^-1 of eq. (5), collocated at the tool, for a
// non-redundant (6-joint) chain; and its diagonal, which is what eq. (38) needs (M_E = k_M diag Λ).
#pragma once

#include "firmware/model/jacobian.hpp"
#include "firmware/model/mass_matrix.hpp"
#include "firmware/num/lu_solve.hpp"

namespace cograsp::model {

// J as a plain 6x6 matrix of one representation T (rows vx vy vz wx wy wz): the linear rows in
// m/rad and the angular rows in rad/rad share T's format.
template <class T, class Q>
constexpr num::Matrix<T, 6, 6> jacobian_matrix(const Jacobian<Q, 6>& J) {
  num::Matrix<T, 6, 6> m{};
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 3; ++r) {
      m(r, j) = num::narrow<T>(J.linear[j][r]);
      m(r + 3, j) = num::narrow<T>(J.angular[j][r]);
    }
  return m;
}

// X = J^-1 by one elimination with six right-hand sides. Returns the smallest pivot met, a measure
// of how close q is to a singularity (0 when J is singular).
template <class T>
constexpr T inverse_jacobian(const num::Matrix<T, 6, 6>& J, num::Matrix<T, 6, 6>& Jinv) {
  Jinv = num::identity<T, 6>();
  return num::lu_solve(J, Jinv).pivot_min;
}

// x = J^-1 b by one elimination with one right-hand side (b in, x out), in J's representation T:
// what the admittance needs each cycle (q''_c from the task-space acceleration), at a sixth of the
// right-hand-side work of the whole inverse. Returns the smallest pivot, as inverse_jacobian.
template <class T>
constexpr T solve_jacobian(const num::Matrix<T, 6, 6>& J, num::Matrix<T, 6, 1>& b) {
  return num::lu_solve(J, b).pivot_min;
}

// Full Λ = X^T M X from X = J^-1 (host use: one representation for everything).
template <class T>
constexpr void task_space_mass_matrix(const num::Matrix<T, 6, 6>& Jinv, const JointMatrix<T, 6>& M,
                                      num::Matrix<T, 6, 6>& Lambda) {
  num::Matrix<T, 6, 6> MX = num::Matrix<T, 6, 6>::zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) MX(i, j) = MX(i, j) + num::narrow<T>(M[i][k] * Jinv(k, j));
  Lambda = num::Matrix<T, 6, 6>::zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) Lambda(i, j) = Lambda(i, j) + num::narrow<T>(Jinv(k, i) * MX(k, j));
}

// The diagonal of Λ: m_1..m_3 in kg (linear rows), m_4..m_6 in kg m^2 (angular rows).
template <class Linear, class Angular>
struct TaskSpaceMassDiagonal {
  Array<Linear, 3> linear;
  Array<Angular, 3> angular;
};

// diag(Λ)_k = x_k^T M x_k, x_k the k-th column of X = J^-1. TMXv and TMXw hold the entries of M x_k
// for the linear and the angular columns, TLv and TLw the results.
template <class TMXv, class TMXw, class TLv, class TLw, class T, class TM>
constexpr TaskSpaceMassDiagonal<TLv, TLw> task_space_mass_diagonal(const num::Matrix<T, 6, 6>& Jinv,
                                                                   const JointMatrix<TM, 6>& M) {
  auto row_of = [&](auto mx_type, int k) {
    using TMX = decltype(mx_type);
    Array<TMX, 6> Mx{};
    for (int i = 0; i < 6; ++i) Mx[i] = num::narrow<TMX>(num::sum_of<6>([&](int j) { return M[i][j] * Jinv(j, k); }));
    return num::sum_of<6>([&](int i) { return Jinv(i, k) * Mx[i]; });
  };
  TaskSpaceMassDiagonal<TLv, TLw> d{};
  for (int k = 0; k < 3; ++k) {
    d.linear[k] = num::narrow<TLv>(row_of(TMXv{}, k));
    d.angular[k] = num::narrow<TLw>(row_of(TMXw{}, k + 3));
  }
  return d;
}

}  // namespace cograsp::model
