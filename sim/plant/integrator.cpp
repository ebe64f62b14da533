#include "sim/plant/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/plant/dense_lu_solver.hpp"

namespace cograsp::sim {
namespace {

// The Jacobian by forward differences, reused across ticks: CVODE restarts at every tick (the
// torques jump) and would otherwise rebuild it each time, 43 plant evaluations for one tick's 20.
// A stale Jacobian only slows Newton's convergence; when CVODE asks again within the same tick (a
// convergence failure) or after kJacobianReuse setups, it is rebuilt.
struct JacobianCache {
  const Plant* plant = nullptr;
  int n = 0;              // the plant's state count
  std::vector<double> J;  // column-major, n²
  double t_last_call = -1;
  long uses = 0;
  long evaluations = 0;  // of the plant, by CVODE and by the differences here
};
constexpr long kJacobianReuse = 25;

int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<JacobianCache*>(user);
  ++c->evaluations;
  c->plant->derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

void update_jacobian(JacobianCache& c, double t, double* y, const double* f0, double* f1) {
  const int n = c.n;
  c.J.assign(n * n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double scale = j >= Plant::kBristles ? 1e-4 : 1.0;
    const double d = 1.5e-8 * std::max(std::abs(y[j]), scale);
    const double keep = y[j];
    y[j] = keep + d;
    c.plant->derivatives(t, y, f1);
    ++c.evaluations;
    y[j] = keep;
    for (int i = 0; i < n; ++i) c.J[j * n + i] = (f1[i] - f0[i]) / d;
  }
  c.uses = 0;
}

// The Newton matrix A = I − γJ, written directly: CVODE's default keeps its own copy of J and scales
// it into A in two more passes (docs/sil.md has what that cost). jok false: CVODE holds J to be
// stale, and it is rebuilt unless it has served fewer than kJacobianReuse setups.
int linear_system(realtype t, N_Vector y, N_Vector fy, SUNMatrix A, booleantype jok, booleantype* jcur, realtype gamma,
                  void* user, N_Vector tmp1, N_Vector, N_Vector) {
  auto* c = static_cast<JacobianCache*>(user);
  if (!jok) {
    const bool again = t == c->t_last_call;
    c->t_last_call = t;
    if (c->J.empty() || again || ++c->uses > kJacobianReuse)
      update_jacobian(*c, t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), N_VGetArrayPointer(tmp1));
  }
  *jcur = !jok;
  const int n = c->n;
  double* a = SUNDenseMatrix_Data(A);  // column-major, like J
  for (int k = 0; k < n * n; ++k) a[k] = -gamma * c->J[k];
  for (int i = 0; i < n; ++i) a[i * n + i] += 1.0;
  return 0;
}

int root(realtype, N_Vector y, realtype* g, void* user) {
  static_cast<const JacobianCache*>(user)->plant->roots(N_VGetArrayPointer(y), g);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed (" + std::to_string(flag) + ")");
}

}  // namespace

Integrator::Integrator(const Plant& plant, const std::vector<double>& y0, double rtol) : plant_(&plant) {
  const int n = plant.state_count();
  if (y0.size() != static_cast<std::size_t>(n)) throw std::invalid_argument("plant state size");
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  context_ = ctx;
  N_Vector y = N_VNew_Serial(n, ctx);
  for (int i = 0; i < n; ++i) NV_Ith_S(y, i) = y0[i];
  y_ = y;
  void* mem = CVodeCreate(CV_BDF, ctx);
  if (!mem) throw std::runtime_error("CVODE: CVodeCreate failed");
  cvode_ = mem;
  check(CVodeInit(mem, rhs, 0.0, y), "CVodeInit");
  // Absolute tolerances: 1e-8 rad for joint and motor angles and the object's pose, 1e-6 for
  // velocities, 1e-9 m for bristles.
  N_Vector atol = N_VNew_Serial(n, ctx);
  for (int i = 0; i < n; ++i) NV_Ith_S(atol, i) = 1e-6;
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      NV_Ith_S(atol, r * Plant::kRobotStates + j) = 1e-8;
      if (n == Plant::kElasticStates) NV_Ith_S(atol, Plant::kMotors + r * Plant::kRobotStates + j) = 1e-8;
    }
  for (int k = 0; k < 7; ++k) NV_Ith_S(atol, Plant::kObject + k) = 1e-8;
  for (int k = 0; k < 6; ++k) NV_Ith_S(atol, Plant::kBristles + k) = 1e-9;
  check(CVodeSVtolerances(mem, rtol, atol), "CVodeSVtolerances");
  N_VDestroy(atol);
  jacobian_ = new JacobianCache{plant_, n, {}, -1, 0, 0};
  check(CVodeSetUserData(mem, jacobian_), "CVodeSetUserData");
  SUNMatrix A = SUNDenseMatrix(n, n, ctx);
  matrix_ = A;
  SUNLinearSolver LS = n == Plant::kElasticStates ? make_dense_lu_solver<Plant::kElasticStates>(ctx)
                                                  : make_dense_lu_solver<Plant::kRigidStates>(ctx);
  solver_ = LS;
  check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
  check(CVodeSetLinSysFn(mem, linear_system), "CVodeSetLinSysFn");
  // The step size ramps up after every restart; refactorising the Newton matrix at every 30 %
  // change of γ (the default) would cost more than the plant itself.
  check(CVodeSetDeltaGammaMaxLSetup(mem, 2.0), "CVodeSetDeltaGammaMaxLSetup");
  check(CVodeRootInit(mem, 2, root), "CVodeRootInit");
  check(CVodeSetMaxNumSteps(mem, 100000), "CVodeSetMaxNumSteps");
}

Integrator::~Integrator() {
  delete static_cast<JacobianCache*>(jacobian_);
  void* mem = cvode_;
  CVodeFree(&mem);
  SUNLinSolFree(static_cast<SUNLinearSolver>(solver_));
  SUNMatDestroy(static_cast<SUNMatrix>(matrix_));
  N_VDestroy(static_cast<N_Vector>(y_));
  SUNContext ctx = static_cast<SUNContext>(context_);
  SUNContext_Free(&ctx);
}

const double* Integrator::state() const {
  return N_VGetArrayPointer(static_cast<N_Vector>(y_));
}

void Integrator::restart() {
  check(CVodeReInit(cvode_, t_, static_cast<N_Vector>(y_)), "CVodeReInit");
}

long Integrator::rhs_evaluations() const {
  return static_cast<const JacobianCache*>(jacobian_)->evaluations;
}

long Integrator::steps() const {
  long n = 0;
  CVodeGetNumSteps(cvode_, &n);
  return total_steps_ + n;
}

long Integrator::setups() const {
  long n = 0;
  CVodeGetNumLinSolvSetups(cvode_, &n);
  return total_setups_ + n;
}

void Integrator::advance_to(double t_end, std::vector<RootEvent>& events) {
  long n = 0, ls = 0;
  CVodeGetNumSteps(cvode_, &n);
  CVodeGetNumLinSolvSetups(cvode_, &ls);
  total_steps_ += n, total_setups_ += ls;
  restart();
  // The first step after a restart: a twentieth of the tick instead of CVODE's own, much smaller
  // estimate (a quarter of the tick is too long and is rejected).
  check(CVodeSetInitStep(cvode_, 0.05 * (t_end - t_)), "CVodeSetInitStep");
  check(CVodeSetStopTime(cvode_, t_end), "CVodeSetStopTime");
  N_Vector y = static_cast<N_Vector>(y_);
  while (t_ < t_end) {
    realtype t = t_;
    const int flag = CVode(cvode_, t_end, y, &t, CV_NORMAL);
    check(flag, "CVode");
    t_ = t;
    if (flag == CV_ROOT_RETURN) {
      int found[2] = {0, 0};
      CVodeGetRootInfo(cvode_, found);
      for (int i = 0; i < 2; ++i)
        if (found[i]) events.push_back({t_, i, found[i] > 0});  // penetration rising through zero: onset
    }
    if (flag == CV_TSTOP_RETURN) break;
  }
  t_ = t_end;
}

}  // namespace cograsp::sim
