// The plant's dense LU against SUNDIALS' own dense solver (the same algorithm, so the same pivots)
// and against the definition: A x = b, A A⁻¹ = I. Tolerances are rounding of double over the 43-state
// elimination (1e-14 residuals, 1e-13 between the two solvers, 1e-12 for the inverse).
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/plant/dense_lu.hpp"
#include "sim/plant/dense_lu_solver.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {
namespace {

constexpr int n = Plant::kRigidStates;

// A Newton-matrix-like system: I − γJ with a random J whose entries span twelve decades, as the
// plant's do (contact stiffness against joint inertia).
std::vector<double> newton_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), decade(-6, 6);
  std::vector<double> a(n * n);
  const double gamma = 1e-5;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) a[c * n + r] = (r == c ? 1.0 : 0.0) - gamma * u(rng) * std::pow(10.0, decade(rng));
  return a;
}

double residual_norm(const std::vector<double>& a, const std::vector<double>& x, const std::vector<double>& b) {
  double worst = 0;
  for (int r = 0; r < n; ++r) {
    double s = -b[r], scale = std::abs(b[r]);
    for (int c = 0; c < n; ++c) s += a[c * n + r] * x[c], scale += std::abs(a[c * n + r] * x[c]);
    worst = std::max(worst, std::abs(s) / scale);
  }
  return worst;
}

TEST(DenseLu, SolvesToRoundOffAndMatchesSundialsDenseSolver) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector x = N_VNew_Serial(n, ctx), b = N_VNew_Serial(n, ctx);
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  SUNLinearSolver reference = SUNLinSol_Dense(b, A, ctx);
  SUNLinearSolver ours = make_dense_lu_solver<n>(ctx);
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst_residual = 0, worst_difference = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<double> a = newton_matrix(rng);
    std::vector<double> rhs(n);
    for (double& v : rhs) v = u(rng);

    for (int k = 0; k < n * n; ++k) SUNDenseMatrix_Data(A)[k] = a[k];
    ASSERT_EQ(SUNLinSolSetup(ours, A), SUNLS_SUCCESS);
    for (int i = 0; i < n; ++i) NV_Ith_S(b, i) = rhs[i];
    ASSERT_EQ(SUNLinSolSolve(ours, A, x, b, 0), SUNLS_SUCCESS);
    const std::vector<double> x_ours(N_VGetArrayPointer(x), N_VGetArrayPointer(x) + n);
    worst_residual = std::max(worst_residual, residual_norm(a, x_ours, rhs));

    ASSERT_EQ(SUNLinSolSetup(reference, A), SUNLS_SUCCESS);  // factors A in place
    ASSERT_EQ(SUNLinSolSolve(reference, A, x, b, 0), SUNLS_SUCCESS);
    for (int i = 0; i < n; ++i)
      worst_difference = std::max(worst_difference, std::abs(x_ours[i] - NV_Ith_S(x, i)) / (1 + std::abs(x_ours[i])));
  }
  EXPECT_LT(worst_residual, 1e-14);
  EXPECT_LT(worst_difference, 1e-13);
  SUNLinSolFree(ours);
  SUNLinSolFree(reference);
  SUNMatDestroy(A);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNContext_Free(&ctx);
}

TEST(DenseLu, SolvesForTheInverse) {
  std::mt19937 rng(7);
  const std::vector<double> a = newton_matrix(rng);
  DenseLu<n> lu;
  ASSERT_TRUE(lu.factor(a.data()));
  // Column c of A⁻¹ by solving for e_c, then A A⁻¹ = I.
  double worst = 0;
  for (int c = 0; c < n; ++c) {
    std::vector<double> e(n, 0.0);
    e[c] = 1;
    std::vector<double> col = e;
    lu.solve(col.data());
    for (int r = 0; r < n; ++r) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += a[k * n + r] * col[k];
      worst = std::max(worst, std::abs(s - e[r]));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(DenseLu, ReportsASingularMatrix) {
  std::mt19937 rng(11);
  std::vector<double> a = newton_matrix(rng);
  for (int r = 0; r < n; ++r) a[17 * n + r] = 0;  // a zero column: singular whatever the pivoting
  DenseLu<n> lu;
  EXPECT_FALSE(lu.factor(a.data()));
}

}  // namespace
}  // namespace cograsp::sim
