#include "sim/plant/stage_newton_solver.hpp"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>

#include <new>

namespace cograsp::sim {
namespace {

struct Content {
  std::vector<int> quadrature_rows;  // f_I,i ≡ 0
  N_Vector delta = nullptr;
  SUNNonlinSolSysFn residual = nullptr;
  SUNNonlinSolLSetupFn setup = nullptr;
  SUNNonlinSolLSolveFn solve = nullptr;
  SUNNonlinSolConvTestFn converged = nullptr;
  void* test_data = nullptr;
  int max_iterations = 3;
  int iteration = 0;
  long iterations = 0, failures = 0;
  booleantype jacobian_current = SUNFALSE;
};

Content& content(SUNNonlinearSolver s) {
  return *static_cast<Content*>(s->content);
}

SUNNonlinearSolver_Type type(SUNNonlinearSolver) {
  return SUNNONLINEARSOLVER_ROOTFIND;
}

int initialize(SUNNonlinearSolver s) {
  Content& c = content(s);
  c.iteration = 0, c.jacobian_current = SUNFALSE;
  return c.residual && c.solve && c.converged ? SUN_NLS_SUCCESS : SUN_NLS_MEM_NULL;
}

// The start: zero, but the quadrature rows' own part of the stage, s_i (ARKODE's sdata).
void start(const Content& c, N_Vector z_cor, void* arkode_mem) {
  N_VConst(0.0, z_cor);
  realtype t = 0, gamma = 0;
  N_Vector z_pred = nullptr, z = nullptr, f_I = nullptr, sdata = nullptr;
  void* user = nullptr;
  if (ARKStepGetNonlinearSystemData(arkode_mem, &t, &z_pred, &z, &f_I, &gamma, &sdata, &user) != ARK_SUCCESS) return;
  double* x = N_VGetArrayPointer(z_cor);
  const double* s = N_VGetArrayPointer(sdata);
  for (const int i : c.quadrature_rows) x[i] = s[i];
}

// One attempt: residual, an optional setup, then iterations until ARKODE's test says done.
int iterate(Content& c, SUNNonlinearSolver s, N_Vector z_cor, N_Vector w, realtype tol, booleantype setup,
            booleantype jacobian_bad, void* mem) {
  int flag = c.residual(z_cor, c.delta, mem);
  if (flag != SUN_NLS_SUCCESS) return flag;
  if (setup) {
    flag = c.setup(jacobian_bad, &c.jacobian_current, mem);
    if (flag != SUN_NLS_SUCCESS) return flag;
  }
  for (c.iteration = 0;;) {
    ++c.iterations;
    N_VScale(-1.0, c.delta, c.delta);
    flag = c.solve(c.delta, mem);
    if (flag != SUN_NLS_SUCCESS) return flag;
    N_VLinearSum(1.0, z_cor, 1.0, c.delta, z_cor);
    flag = c.converged(s, z_cor, c.delta, tol, w, c.test_data);
    if (flag != SUN_NLS_CONTINUE) return flag;
    if (++c.iteration >= c.max_iterations) return SUN_NLS_CONV_RECVR;
    flag = c.residual(z_cor, c.delta, mem);
    if (flag != SUN_NLS_SUCCESS) return flag;
  }
}

int solve(SUNNonlinearSolver s, N_Vector, N_Vector z_cor, N_Vector w, realtype tol, booleantype setup, void* mem) {
  Content& c = content(s);
  start(c, z_cor, mem);
  int flag = iterate(c, s, z_cor, w, tol, setup, SUNFALSE, mem);
  // A recoverable failure with a Newton matrix that was not fresh: once more with a new one.
  if (flag > 0 && !c.jacobian_current && c.setup) {
    ++c.failures;
    start(c, z_cor, mem);
    flag = iterate(c, s, z_cor, w, tol, SUNTRUE, SUNTRUE, mem);
  }
  if (flag == SUN_NLS_SUCCESS) {
    c.jacobian_current = SUNFALSE;
    return flag;
  }
  ++c.failures;
  return flag;
}

int free_solver(SUNNonlinearSolver s) {
  if (!s) return SUN_NLS_SUCCESS;
  if (s->content) {
    N_VDestroy(content(s).delta);
    delete static_cast<Content*>(s->content);
    s->content = nullptr;
  }
  SUNNonlinSolFreeEmpty(s);
  return SUN_NLS_SUCCESS;
}

int set_residual(SUNNonlinearSolver s, SUNNonlinSolSysFn f) {
  content(s).residual = f;
  return SUN_NLS_SUCCESS;
}
int set_setup(SUNNonlinearSolver s, SUNNonlinSolLSetupFn f) {
  content(s).setup = f;
  return SUN_NLS_SUCCESS;
}
int set_solve(SUNNonlinearSolver s, SUNNonlinSolLSolveFn f) {
  content(s).solve = f;
  return SUN_NLS_SUCCESS;
}
int set_test(SUNNonlinearSolver s, SUNNonlinSolConvTestFn f, void* data) {
  content(s).converged = f, content(s).test_data = data;
  return SUN_NLS_SUCCESS;
}
int set_max_iterations(SUNNonlinearSolver s, int n) {
  if (n < 1) return SUN_NLS_ILL_INPUT;
  content(s).max_iterations = n;
  return SUN_NLS_SUCCESS;
}
int iterations(SUNNonlinearSolver s, long* n) {
  *n = content(s).iterations;
  return SUN_NLS_SUCCESS;
}
int current_iteration(SUNNonlinearSolver s, int* n) {
  *n = content(s).iteration;
  return SUN_NLS_SUCCESS;
}
int failures(SUNNonlinearSolver s, long* n) {
  *n = content(s).failures;
  return SUN_NLS_SUCCESS;
}

}  // namespace

SUNNonlinearSolver make_stage_newton_solver(SUNContext context, N_Vector like, const std::vector<bool>& zero_rows) {
  SUNNonlinearSolver s = SUNNonlinSolNewEmpty(context);
  if (!s) throw std::bad_alloc();
  s->ops->gettype = type;
  s->ops->initialize = initialize;
  s->ops->solve = solve;
  s->ops->free = free_solver;
  s->ops->setsysfn = set_residual;
  s->ops->setlsetupfn = set_setup;
  s->ops->setlsolvefn = set_solve;
  s->ops->setctestfn = set_test;
  s->ops->setmaxiters = set_max_iterations;
  s->ops->getnumiters = iterations;
  s->ops->getcuriter = current_iteration;
  s->ops->getnumconvfails = failures;
  auto* c = new Content{};
  s->content = c;
  c->delta = N_VClone(like);
  for (int i = 0; i < static_cast<int>(zero_rows.size()); ++i)
    if (zero_rows[i]) c->quadrature_rows.push_back(i);
  return s;
}

}  // namespace cograsp::sim
