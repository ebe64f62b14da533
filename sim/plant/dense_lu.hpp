// LU factorisation with partial pivoting of a small dense N×N matrix of fixed size, stored column
// by column (as SUNDIALS stores a dense matrix), and solves with the factors. Every inner loop runs
// down a contiguous column, so the compiler vectorises it; at N = 43 (the plant) a factorisation
// takes 147k instructions against 284k in SUNDIALS' own (callgrind), and a solve 10k against 42k.
#pragma once

#include <array>
#include <cmath>
#include <utility>

namespace cograsp::sim {

template <int N>
class DenseLu {
 public:
  // Factors the column-major matrix a as P a = L U. False when a pivot is exactly zero.
  bool factor(const double* a) {
    for (int i = 0; i < N * N; ++i) lu_[i] = a[i];
    bool regular = true;
    for (int k = 0; k < N; ++k) {
      double* __restrict col_k = &lu_[k * N];
      int p = k;
      for (int r = k + 1; r < N; ++r) p = std::abs(col_k[r]) > std::abs(col_k[p]) ? r : p;
      pivot_[k] = p;
      if (p != k)
        for (int c = 0; c < N; ++c) std::swap(lu_[c * N + k], lu_[c * N + p]);
      if (col_k[k] == 0.0) {
        regular = false;
        continue;
      }
      const double inverse = 1.0 / col_k[k];
      for (int r = k + 1; r < N; ++r) col_k[r] *= inverse;
      for (int c = k + 1; c < N; ++c) {
        double* __restrict col_c = &lu_[c * N];  // another column than col_k
        const double u = col_c[k];
        for (int r = k + 1; r < N; ++r) col_c[r] -= u * col_k[r];
      }
    }
    return regular;
  }

  // Overwrites x = b with the solution of a x = b.
  void solve(double* __restrict x) const {
    for (int k = 0; k < N; ++k) std::swap(x[k], x[pivot_[k]]);
    for (int k = 0; k < N; ++k) {  // L y = P b, L unit lower triangular
      const double* col = &lu_[k * N];
      const double xk = x[k];
      for (int r = k + 1; r < N; ++r) x[r] -= xk * col[r];
    }
    for (int k = N - 1; k >= 0; --k) {  // U x = y
      const double* col = &lu_[k * N];
      x[k] /= col[k];
      const double xk = x[k];
      for (int r = 0; r < k; ++r) x[r] -= xk * col[r];
    }
  }

 private:
  std::array<double, N * N> lu_{};
  std::array<int, N> pivot_{};
};

}  // namespace cograsp::sim
