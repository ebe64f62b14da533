// The reduced Newton solver against SUNDIALS' own dense LU and against the definition A x = b, on
// Newton matrices I − γJ whose J has the plant's shape: rows that are all zero (positions), rows with
// entries spanning twelve decades (contact stiffness against joint inertia) and rows that couple to
// one other unknown only (the rotors), which it eliminates ahead of its LU.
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

constexpr double kGamma = 1e-5;

// Column-major J: row i is zero unless coupled(i); a row that is a rotor's has its diagonal and one
// other entry, in the row rotor(i) (or none when that is negative).
template <class Coupled, class Rotor>
std::vector<double> jacobian(std::mt19937& rng, Coupled coupled, Rotor rotor) {
  std::uniform_real_distribution<double> u(-1, 1), decade(-6, 6);
  std::vector<double> J(n * n);
  for (int r = 0; r < n; ++r) {
    if (!coupled(r)) continue;
    const int partner = rotor(r);
    for (int c = 0; c < n; ++c)
      if (partner == -2 || c == r || c == partner) J[c * n + r] = u(rng) * std::pow(10.0, decade(rng));
  }
  return J;
}

std::vector<double> newton_matrix(const std::vector<double>& J) {
  std::vector<double> a(n * n);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) a[c * n + r] = (r == c ? 1.0 : 0.0) - kGamma * J[c * n + r];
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
  // The motors' rates see their own joint's rate only; -2: a dense row.
  const auto rotor_partner = [](int i) {
    if (i < Plant::kMotors) return -2;
    const int r = (i - Plant::kMotors) / Plant::kRobotStates, j = (i - Plant::kMotors) % Plant::kRobotStates - 6;
    return r * Plant::kRobotStates + 6 + j;
  };
  const auto dense_rows = [](int) { return -2; };
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<double> J = trial % 3 == 0 ? jacobian(
                                                       rng, [](int) { return true; }, dense_rows)
                                  : trial % 3 == 1 ? jacobian(rng, plant_rows, dense_rows)
                                                   : jacobian(rng, plant_rows, rotor_partner);
    const std::vector<double> a = newton_matrix(J);
    std::vector<double> b(n);
    for (double& v : b) v = u(rng);
    set_newton_jacobian(reduced, J.data());
    set_newton_gamma(reduced, kGamma);
    const std::vector<double> x = solve_with(reduced, ctx, a, b), x_dense = solve_with(dense, ctx, a, b);
    EXPECT_LT(relative_residual(a, x, b), 1e-14) << "trial " << trial;
    // Both backward stable (the residual above): apart by what the matrix's condition allows.
    for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], x_dense[i], 1e-11 * (1 + std::abs(x_dense[i]))) << i;
  }
  SUNLinSolFree(reduced), SUNLinSolFree(dense), SUNMatDestroy(shape), N_VDestroy(tmpl);
  SUNContext_Free(&ctx);
}

// Without damping or contact every row couples to itself alone within S (the plant's energy test):
// nothing is left for the LU, and each row is solved by its own diagonal.
TEST(ReducedNewtonSolver, SolvesWhenEveryRowIsEliminated) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  SUNLinearSolver s = make_reduced_newton_solver(ctx, n);
  std::vector<double> J(n * n);
  for (int i = 0; i < n; i += 2) J[i * n + i] = 1e4 * (1 + i);
  set_newton_jacobian(s, J.data());
  set_newton_gamma(s, kGamma);
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + i;
  const std::vector<double> a = newton_matrix(J), x = solve_with(s, ctx, a, b);
  for (int i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(x[i], b[i] / a[i * n + i]) << i;
  SUNLinSolFree(s);
  SUNContext_Free(&ctx);
}

// A zero pivot is refused (ARKODE then retries a smaller step), in the core and in a rotor's row.
TEST(ReducedNewtonSolver, RefusesASingularCoupledBlock) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  SUNLinearSolver s = make_reduced_newton_solver(ctx, n);
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  const double gamma = 1.0 / 65536;  // a power of two: 1 − γ / γ is exactly zero
  std::vector<double> J(n * n);
  J[5 * n + 5] = 1 / gamma;  // row 5 coupled to itself alone and A's diagonal there zero: singular
  J[6 * n + 5] = 1;          // and to row 6 of the dense rows 6…9: row 5 is a chain row
  for (int r = 6; r <= 9; ++r)
    for (int c = 6; c <= 9; ++c) J[c * n + r] = 0.5;
  set_newton_jacobian(s, J.data());
  set_newton_gamma(s, gamma);
  EXPECT_EQ(SUNLinSolSetup(s, A), SUNLS_LUFACT_FAIL);
  EXPECT_GT(SUNLinSolLastFlag(s), 0);
  set_newton_gamma(s, 2 * gamma);
  EXPECT_EQ(SUNLinSolSetup(s, A), SUNLS_SUCCESS);
  // Rows 7…9 dense, and rows 8 and 9 of A both (1, 1, 1) there: singular in the core.
  std::vector<double> core(n * n);
  for (int c = 7; c <= 9; ++c) {
    core[c * n + 7] = 0.5;
    core[c * n + 8] = ((c == 8 ? 1.0 : 0.0) - 1.0) / gamma;
    core[c * n + 9] = ((c == 9 ? 1.0 : 0.0) - 1.0) / gamma;
  }
  set_newton_jacobian(s, core.data());
  set_newton_gamma(s, gamma);
  EXPECT_EQ(SUNLinSolSetup(s, A), SUNLS_LUFACT_FAIL);
  SUNLinSolFree(s), SUNMatDestroy(A);
  SUNContext_Free(&ctx);
}

}  // namespace
}  // namespace cograsp::sim
