// The stage Newton solver inside ARKStep, on a damped oscillator split as the plant is (the position
// row explicit, x' = v; the rate implicit, v' = −ω² x − 2ζω v): it integrates to the closed-form
// solution as SUNDIALS' own Newton does, and it evaluates f_I at one position per stage, where
// SUNDIALS' Newton first evaluates it at the predictor's.
#include "sim/plant/stage_newton_solver.hpp"

#include <arkode/arkode_arkstep.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <cmath>
#include <vector>

namespace cograsp::sim {
namespace {

constexpr double kOmega = 2000.0, kZeta = 0.7;  // stiff at a 1 ms step: ω h = 2

// The positions f_I saw in each nonlinear solve (each implicit stage): the solver's solve is wrapped
// to mark where one begins and ends.
struct Oscillator {
  struct Solve {
    double first = 0, last = 0;
    int calls = 0;
  };
  std::vector<Solve> solves;
  bool solving = false;
};

Oscillator* g_oscillator = nullptr;
int (*g_solve)(SUNNonlinearSolver, N_Vector, N_Vector, N_Vector, realtype, booleantype, void*) = nullptr;

int marked_solve(SUNNonlinearSolver s, N_Vector y0, N_Vector y, N_Vector w, realtype tol, booleantype setup,
                 void* mem) {
  g_oscillator->solves.emplace_back();
  g_oscillator->solving = true;
  const int flag = g_solve(s, y0, y, w, tol, setup, mem);
  g_oscillator->solving = false;
  return flag;
}

int explicit_part(realtype, N_Vector y, N_Vector ydot, void*) {
  NV_Ith_S(ydot, 0) = NV_Ith_S(y, 1);
  NV_Ith_S(ydot, 1) = 0;
  return 0;
}

int implicit_part(realtype, N_Vector y, N_Vector ydot, void* user) {
  auto* o = static_cast<Oscillator*>(user);
  if (o->solving) {
    Oscillator::Solve& s = o->solves.back();
    s.last = NV_Ith_S(y, 0);
    if (s.calls++ == 0) s.first = s.last;
  }
  NV_Ith_S(ydot, 0) = 0;
  NV_Ith_S(ydot, 1) = -kOmega * kOmega * NV_Ith_S(y, 0) - 2 * kZeta * kOmega * NV_Ith_S(y, 1);
  return 0;
}

int jacobian(realtype, N_Vector, N_Vector, SUNMatrix J, void*, N_Vector, N_Vector, N_Vector) {
  SM_ELEMENT_D(J, 0, 0) = 0, SM_ELEMENT_D(J, 0, 1) = 0;
  SM_ELEMENT_D(J, 1, 0) = -kOmega * kOmega, SM_ELEMENT_D(J, 1, 1) = -2 * kZeta * kOmega;
  return 0;
}

// x(t) from x(0) = 1, v(0) = 0.
double closed_form(double t) {
  const double wd = kOmega * std::sqrt(1 - kZeta * kZeta);
  return std::exp(-kZeta * kOmega * t) * (std::cos(wd * t) + kZeta * kOmega / wd * std::sin(wd * t));
}

struct Outcome {
  double x_error = 0;
  long stages_with_two_positions = 0, stages = 0;  // first and last position apart by more than rounding
};

Outcome integrate(bool stage_newton) {
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  N_Vector y = N_VNew_Serial(2, ctx);
  NV_Ith_S(y, 0) = 1, NV_Ith_S(y, 1) = 0;
  void* mem = ARKStepCreate(explicit_part, implicit_part, 0.0, y, ctx);
  Oscillator o;
  ARKStepSetUserData(mem, &o);
  ARKStepSetTableNum(mem, ARKODE_ARK436L2SA_DIRK_6_3_4, ARKODE_ARK436L2SA_ERK_6_3_4);
  ARKStepSStolerances(mem, 1e-8, 1e-10);
  SUNNonlinearSolver nls = stage_newton ? make_stage_newton_solver(ctx, y, {true, false}) : SUNNonlinSol_Newton(y, ctx);
  g_solve = nls->ops->solve, g_oscillator = &o;
  nls->ops->solve = marked_solve;
  EXPECT_EQ(ARKStepSetNonlinearSolver(mem, nls), ARK_SUCCESS);
  SUNMatrix A = SUNDenseMatrix(2, 2, ctx);
  SUNLinearSolver ls = SUNLinSol_Dense(y, A, ctx);
  ARKStepSetLinearSolver(mem, ls, A);
  ARKStepSetJacFn(mem, jacobian);
  ARKStepSetLSetupFrequency(mem, 1);  // a Newton matrix for every step's γ: converged stages
  Outcome run;
  for (int k = 1; k <= 20; ++k) {
    realtype t = 0;
    ARKStepSetStopTime(mem, 1e-4 * k);  // as the plant's ticks: no interpolated output
    EXPECT_GE(ARKStepEvolve(mem, 1e-4 * k, y, &t, ARK_NORMAL), 0);
    run.x_error = std::max(run.x_error, std::abs(NV_Ith_S(y, 0) - closed_form(t)));
  }
  for (const Oscillator::Solve& c : o.solves) {
    ++run.stages;
    if (std::abs(c.first - c.last) > 1e-14) ++run.stages_with_two_positions;
  }
  ARKStepFree(&mem);
  SUNNonlinSolFree(nls);
  SUNLinSolFree(ls), SUNMatDestroy(A), N_VDestroy(y), SUNContext_Free(&ctx);
  return run;
}

TEST(StageNewtonSolver, IntegratesTheOscillatorAsSundialsNewtonDoes) {
  const Outcome ours = integrate(true), theirs = integrate(false);
  EXPECT_LT(ours.x_error, 1e-8);
  EXPECT_LT(theirs.x_error, 1e-8);
  EXPECT_GT(ours.stages, 20);
}

TEST(StageNewtonSolver, EvaluatesTheImplicitPartAtTheStagesOwnPosition) {
  const Outcome ours = integrate(true), theirs = integrate(false);
  EXPECT_EQ(ours.stages_with_two_positions, 0) << "of " << ours.stages << " stages";
  EXPECT_GT(theirs.stages_with_two_positions, theirs.stages / 2) << "SUNDIALS' Newton starts at the predictor";
}

}  // namespace
}  // namespace cograsp::sim
