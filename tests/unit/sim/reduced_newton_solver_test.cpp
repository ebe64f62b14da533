// The reduced Newton solver against SUNDIALS' own dense LU and against the definition A x = b, on
// Newton-matrix-like systems I − γJ whose J has the plant's shape: rows that are all zero (positions)
// and rows with entries spanning twelve decades (contact stiffness against joint inertia).
#include "sim/plant/reduced_newton_solver.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/plant/plant.hpp"

namespace cograsp::sim {
namespace {

constexpr int n = Plant::kElasticStates;

// Column-major I − γJ; J's row i is zero unless coupled(i).
template <class Coupled>
std::vector<double> newton_matrix(std::mt19937& rng, Coupled coupled) {
  std::uniform_real_distribution<double> u(-1, 1), decade(-6, 6);
  std::vector<double> a(n * n);
  const double gamma = 1e-5;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r)
      a[c * n + r] = (r == c ? 1.0 : 0.0) - (coupled(r) ? gamma * u(rng) * std::pow(10.0, decade(rng)) : 0.0);
  return a;
}

std::vector<double> solve_with(SUNLinearSolver s, SUNContext ctx, const std::vector<double>& a,
                               const std::vector<double>& b) {
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  for (int k = 0; k < n * n; ++k) SUNDenseMatrix_Data(A)[k] = a[k];
  N_Vector x = N_VNew_Serial(n, ctx), rhs = N_VNew_Serial(n, ctx);
  for (int i = 0; i < n; ++i) NV_Ith_S(rhs, i) = b[i];
  EXPECT_EQ(SUNLinSolSetup(s, A), SUNLS_SUCCESS);
  EXPECT_EQ(SUNLinSolSolve(s, A, x, rhs, 0.0), SUNLS_SUCCESS);
  std::vector<double> out(N_VGetArrayPointer(x), N_VGetArrayPointer(x) + n);
  N_VDestroy(x), N_VDestroy(rhs), SUNMatDestroy(A);
  return out;
}

double relative_residual(const std::vector<double>& a, const std::vector<double>& x, const std::vector<double>& b) {
  double worst = 0;
  for (int r = 0; r < n; ++r) {
    double s = -b[r], scale = std::abs(b[r]);
    for (int c = 0; c < n; ++c) s += a[c * n + r] * x[c], scale += std::abs(a[c * n + r] * x[c]);
    worst = std::max(worst, std::abs(s) / scale);
  }
  return worst;
}

TEST(ReducedNewtonSolver, AgreesWithTheDenseLuOnThePlantsShape) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  SUNLinearSolver reduced = make_reduced_newton_solver(ctx, n);
  SUNMatrix shape = SUNDenseMatrix(n, n, ctx);
  N_Vector tmpl = N_VNew_Serial(n, ctx);
  SUNLinearSolver dense = SUNLinSol_Dense(tmpl, shape, ctx);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  // Positions (first six of each robot's twelve, the object's pose, the motors' angles) are not coupled.
  const auto plant_rows = [](int i) {
    if (i < Plant::kObject) return i % Plant::kRobotStates >= 6;
    if (i < Plant::kBristles) return i - Plant::kObject >= 7;
    if (i < Plant::kMotors) return true;
    return (i - Plant::kMotors) % Plant::kRobotStates >= 6;
  };
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> a =
        trial % 2 ? newton_matrix(rng, plant_rows) : newton_matrix(rng, [](int) { return true; });
    std::vector<double> b(n);
    for (double& v : b) v = u(rng);
    const std::vector<double> x = solve_with(reduced, ctx, a, b), x_dense = solve_with(dense, ctx, a, b);
    EXPECT_LT(relative_residual(a, x, b), 1e-14);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], x_dense[i], 1e-12 * (1 + std::abs(x_dense[i]))) << i;
  }
  SUNLinSolFree(reduced), SUNLinSolFree(dense), SUNMatDestroy(shape), N_VDestroy(tmpl);
  SUNContext_Free(&ctx);
}

TEST(ReducedNewtonSolver, RefusesASingularCoupledBlock) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  SUNLinearSolver s = make_reduced_newton_solver(ctx, n);
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  for (int i = 0; i < n; ++i) SUNDenseMatrix_Data(A)[i * n + i] = 1;
  SUNDenseMatrix_Data(A)[5 * n + 5] = 0;  // row 5 coupled (not the identity's) and zero: singular
  EXPECT_EQ(SUNLinSolSetup(s, A), SUNLS_LUFACT_FAIL);
  EXPECT_GT(SUNLinSolLastFlag(s), 0);
  SUNDenseMatrix_Data(A)[5 * n + 5] = 2;
  EXPECT_EQ(SUNLinSolSetup(s, A), SUNLS_SUCCESS);
  SUNLinSolFree(s), SUNMatDestroy(A);
  SUNContext_Free(&ctx);
}

}  // namespace
}  // namespace cograsp::sim
