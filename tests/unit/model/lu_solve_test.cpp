// The solve against a known solution; its rounding grows as 1 / (smallest pivot), which the
// tolerance follows (1e-9 of it: double rounding with margin for the growth).
#include <gtest/gtest.h>

#include <random>

#include "firmware/num/lu_solve.hpp"
#include "firmware/num/scalar_double.hpp"

namespace cograsp::num {
namespace {

TEST(LuSolve, SolvesRandomSystemsAndNeedsPivoting) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 500; ++trial) {
    Matrix<double, 6, 6> A{};
    Matrix<double, 6, 1> x{}, b = Matrix<double, 6, 1>::zero();
    for (int i = 0; i < 6; ++i) {
      x(i, 0) = u(rng);
      for (int j = 0; j < 6; ++j) A(i, j) = u(rng);
    }
    A(0, 0) = 0.0;  // without row exchanges the first pivot would be zero
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) b(i, 0) += A(i, j) * x(j, 0);
    const auto report = lu_solve(A, b);
    EXPECT_GT(report.pivot_min, 0.0);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(b(i, 0), x(i, 0), 1e-9 / report.pivot_min);
  }
}

TEST(LuSolve, ReportsZeroPivotForSingularMatrix) {
  Matrix<double, 3, 3> A{};
  A.a = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}};
  Matrix<double, 3, 1> b{};
  b.a = {{{1}, {2}, {3}}};
  EXPECT_EQ(lu_solve(A, b).pivot_min, 0.0);
}

}  // namespace
}  // namespace cograsp::num
