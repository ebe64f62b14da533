// Cholesky factorisation M = L Lᵀ of a symmetric positive definite N×N matrix (a robot's mass
// matrix), then M⁻¹ b by two triangular solves: the plant solves with one M several times per state.
#pragma once

#include <array>
#include <cmath>

namespace cograsp::sim {

template <int N>
class Cholesky {
 public:
  // False if M is not positive definite (then solve is not meaningful).
  bool factor(const std::array<std::array<double, N>, N>& M) {
    for (int j = 0; j < N; ++j) {
      double d = M[j][j];
      for (int k = 0; k < j; ++k) d -= L_[j][k] * L_[j][k];
      if (!(d > 0)) return false;
      L_[j][j] = std::sqrt(d);
      inverse_diagonal_[j] = 1 / L_[j][j];
      for (int i = j + 1; i < N; ++i) {
        double s = M[i][j];
        for (int k = 0; k < j; ++k) s -= L_[i][k] * L_[j][k];
        L_[i][j] = s * inverse_diagonal_[j];
      }
    }
    return true;
  }

  // b ← M⁻¹ b.
  void solve(double* b) const {
    for (int i = 0; i < N; ++i) {
      double s = b[i];
      for (int k = 0; k < i; ++k) s -= L_[i][k] * b[k];
      b[i] = s * inverse_diagonal_[i];
    }
    for (int i = N - 1; i >= 0; --i) {
      double s = b[i];
      for (int k = i + 1; k < N; ++k) s -= L_[k][i] * b[k];
      b[i] = s * inverse_diagonal_[i];
    }
  }

 private:
  std::array<std::array<double, N>, N> L_{};  // lower triangle used
  std::array<double, N> inverse_diagonal_{};
};

}  // namespace cograsp::sim
