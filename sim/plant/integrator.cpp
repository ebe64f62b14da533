#include "sim/plant/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>
#include <string>

namespace cograsp::sim {
namespace {

int rhs(realtype, N_Vector y, N_Vector ydot, void* user) {
  static_cast<const Plant*>(user)->derivatives(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int root(realtype, N_Vector y, realtype* g, void* user) {
  static_cast<const Plant*>(user)->roots(N_VGetArrayPointer(y), g);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed (" + std::to_string(flag) + ")");
}

}  // namespace

Integrator::Integrator(const Plant& plant, const std::vector<double>& y0, double rtol) : plant_(&plant) {
  if (y0.size() != static_cast<std::size_t>(Plant::kStates)) throw std::invalid_argument("plant state size");
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  context_ = ctx;
  N_Vector y = N_VNew_Serial(Plant::kStates, ctx);
  for (int i = 0; i < Plant::kStates; ++i) NV_Ith_S(y, i) = y0[i];
  y_ = y;
  void* mem = CVodeCreate(CV_BDF, ctx);
  if (!mem) throw std::runtime_error("CVODE: CVodeCreate failed");
  cvode_ = mem;
  check(CVodeInit(mem, rhs, 0.0, y), "CVodeInit");
  // Absolute tolerances: 1e-9 m and rad for positions, 1e-7 for velocities, 1e-10 m for bristles.
  N_Vector atol = N_VNew_Serial(Plant::kStates, ctx);
  for (int i = 0; i < Plant::kStates; ++i) NV_Ith_S(atol, i) = 1e-7;
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) NV_Ith_S(atol, r * Plant::kRobotStates + j) = 1e-9;
  for (int k = 0; k < 7; ++k) NV_Ith_S(atol, Plant::kObject + k) = 1e-9;
  for (int k = 0; k < 6; ++k) NV_Ith_S(atol, Plant::kBristles + k) = 1e-10;
  check(CVodeSVtolerances(mem, rtol, atol), "CVodeSVtolerances");
  N_VDestroy(atol);
  check(CVodeSetUserData(mem, const_cast<Plant*>(plant_)), "CVodeSetUserData");
  SUNMatrix A = SUNDenseMatrix(Plant::kStates, Plant::kStates, ctx);
  matrix_ = A;
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
  solver_ = LS;
  check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
  check(CVodeRootInit(mem, 2, root), "CVodeRootInit");
  check(CVodeSetMaxNumSteps(mem, 100000), "CVodeSetMaxNumSteps");
}

Integrator::~Integrator() {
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

double* Integrator::mutable_state() {
  return N_VGetArrayPointer(static_cast<N_Vector>(y_));
}

void Integrator::restart() {
  check(CVodeReInit(cvode_, t_, static_cast<N_Vector>(y_)), "CVodeReInit");
}

long Integrator::steps() const {
  long n = 0;
  CVodeGetNumSteps(cvode_, &n);
  return n;
}

void Integrator::advance_to(double t_end, std::vector<RootEvent>& events) {
  restart();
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
