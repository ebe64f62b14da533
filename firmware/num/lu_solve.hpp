// Solve A X = B for a small square A by Gaussian elimination with partial pivoting, dividing only
// once per pivot (into its reciprocal).
//
// A fixed number of steps whatever the data: the pivot search scans every candidate row, rows are
// exchanged through indices chosen with comparisons (no early exit), so the instruction count does
// not depend on the values. A singular A gives a zero pivot; `pivot_min` lets the caller see how
// close A came to that.
#pragma once

#include "firmware/num/matrix.hpp"

namespace cograsp::num {

template <class T>
struct SolveReport {
  T pivot_min;  // smallest |pivot| met: 0 for a singular matrix
};

template <class T>
constexpr T abs_value(const T& x) {
  return select(sign(x) < 0, -x, x);
}

template <class T, int N, int K>
constexpr SolveReport<T> lu_solve(Matrix<T, N, N> A, Matrix<T, N, K>& B) {
  T pivot_min = zero<T>();
  std::array<T, N> inverse_pivot{};
  for (int k = 0; k < N; ++k) {
    int p = k;
    for (int r = k + 1; r < N; ++r) p = abs_value(A(r, k)) > abs_value(A(p, k)) ? r : p;
    std::swap(A.a[k], A.a[p]);
    std::swap(B.a[k], B.a[p]);
    const T pivot = A(k, k);
    const T mag = abs_value(pivot);
    pivot_min = (k == 0 || mag < pivot_min) ? mag : pivot_min;
    inverse_pivot[k] = ScalarOps<T>::div(one<T>(), pivot);  // N divisions in all; the rest multiplies
    for (int r = k + 1; r < N; ++r) {
      const T l = narrow<T>(A(r, k) * inverse_pivot[k]);
      // Column k below the pivot would become zero; nothing reads it again, so it is left as is.
      for (int c = k + 1; c < N; ++c) A(r, c) = A(r, c) - narrow<T>(l * A(k, c));
      for (int c = 0; c < K; ++c) B(r, c) = B(r, c) - narrow<T>(l * B(k, c));
    }
  }
  for (int k = N - 1; k >= 0; --k) {
    for (int c = 0; c < K; ++c) {
      auto acc = B(k, c);
      for (int j = k + 1; j < N; ++j) acc = acc - narrow<T>(A(k, j) * B(j, c));
      B(k, c) = narrow<T>(acc * inverse_pivot[k]);
    }
  }
  return {pivot_min};
}

}  // namespace cograsp::num
