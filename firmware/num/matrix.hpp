// A small dense matrix of fixed size and one element type, row-major.
#pragma once

#include <array>
#include <utility>

#include "firmware/num/scalar.hpp"

namespace cograsp::num {

template <class T, int R, int C>
struct Matrix {
  std::array<std::array<T, C>, R> a;

  constexpr T& operator()(int i, int j) { return a[i][j]; }
  constexpr const T& operator()(int i, int j) const { return a[i][j]; }

  static constexpr Matrix zero() {
    Matrix m{};
    for (auto& row : m.a) row.fill(num::zero<T>());
    return m;
  }
};

template <class T, int N>
constexpr Matrix<T, N, N> identity() {
  Matrix<T, N, N> m = Matrix<T, N, N>::zero();
  for (int i = 0; i < N; ++i) m(i, i) = one<T>();
  return m;
}

}  // namespace cograsp::num
