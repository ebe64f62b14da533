#include "sim/plant/integrator.hpp"

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/plant/reduced_newton_solver.hpp"
#include "sim/plant/stage_newton_solver.hpp"
#include "sim/plant/state_vector_ops.hpp"

namespace cograsp::sim {
namespace {

// The implicit part's Jacobian by forward differences, kept while Newton converges with it: ARKODE
// asks again (jok false) after a convergence failure or every few steps, and it is rebuilt then only
// when it has served kJacobianReuse setups or when the same step asks twice.
struct PlantCallbacks {
  const Plant* plant = nullptr;
  int n = 0;
  std::vector<double> J, f0;  // J column-major, n²
  double t_last_call = -1;
  long uses = 0;
  long evaluations = 0;              // of f or f_E
  SUNLinearSolver solver = nullptr;  // the Newton matrix's (elastic joints), handed every new J
};
constexpr long kJacobianReuse = 20;

int rhs_whole(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<PlantCallbacks*>(user);
  ++c->evaluations;
  c->plant->derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int rhs_explicit(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<PlantCallbacks*>(user);
  ++c->evaluations;
  c->plant->explicit_derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int rhs_implicit(realtype, N_Vector y, N_Vector ydot, void* user) {
  static_cast<PlantCallbacks*>(user)->plant->implicit_derivatives(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

void update_jacobian(PlantCallbacks& c, double* y, double* f1) {
  const int n = c.n;
  c.J.assign(static_cast<std::size_t>(n) * n, 0.0);
  c.f0.resize(n);
  c.plant->implicit_derivatives(y, c.f0.data());
  for (int j = 0; j < n; ++j) {
    const double scale = j >= Plant::kBristles && j < Plant::kRigidStates ? 1e-4 : 1.0;
    const double d = 1.5e-8 * std::max(std::abs(y[j]), scale);
    const double keep = y[j];
    y[j] = keep + d;
    c.plant->implicit_derivatives(y, f1);
    y[j] = keep;
    for (int i = 0; i < n; ++i) c.J[j * n + i] = (f1[i] - c.f0[i]) / d;
  }
  c.uses = 0;
}

// The Newton matrix A = I − γJ: J and γ go to the reduced solver, which factors it from them (the
// dense SUNMatrix ARKODE holds stays unused).
int linear_system(realtype t, N_Vector y, N_Vector, SUNMatrix, SUNMatrix, booleantype jok, booleantype* jcur,
                  realtype gamma, void* user, N_Vector tmp1, N_Vector, N_Vector) {
  auto* c = static_cast<PlantCallbacks*>(user);
  if (!jok) {
    const bool again = t == c->t_last_call;
    c->t_last_call = t;
    if (c->J.empty() || again || ++c->uses > kJacobianReuse) {
      update_jacobian(*c, N_VGetArrayPointer(y), N_VGetArrayPointer(tmp1));
      set_newton_jacobian(c->solver, c->J.data());
    }
  }
  *jcur = !jok;
  set_newton_gamma(c->solver, gamma);
  return 0;
}

int root(realtype, N_Vector y, realtype* g, void* user) {
  static_cast<const PlantCallbacks*>(user)->plant->roots(N_VGetArrayPointer(y), g);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("ARKODE: ") + what + " failed (" + std::to_string(flag) + ")");
}

// Absolute tolerances at the default relative one (1e-6), scaled with it: 1e-8 m where the pads touch
// the object, so 1e-8 m over its lever arm at the start for a joint's angle (and its motor's), 1e-8
// for the object's pose, 1e-9 m for bristles, and for every rate (joints, motors, the object) its
// coordinate's tolerance over one 400 µs controller cycle: tighter would resolve the transients
// after every torque step far below what they move the pads (docs/sil.md: against a reference 1e4
// times tighter). The wrist's light links behind their gears are why the arm matters: a tolerance
// of 1e-8 rad on link 6 (15 mm from the patch's rim) made its rate decide three steps of four.
void set_tolerances(void* mem, const Plant& plant, const double* y0, double rtol, SUNContext ctx) {
  const int n = plant.state_count();
  N_Vector atol = N_VNew_Serial(n, ctx);
  const double scale = rtol / 1e-6, at_pad_m = 1e-8, cycle_s = 4e-4;
  for (int i = 0; i < n; ++i) NV_Ith_S(atol, i) = 1e-6;
  const bool elastic = n == Plant::kElasticStates;
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      const double angle = at_pad_m / plant.lever_arm_m(r, j, y0);
      NV_Ith_S(atol, r * Plant::kRobotStates + j) = angle;
      NV_Ith_S(atol, r * Plant::kRobotStates + 6 + j) = angle / cycle_s;
      if (!elastic) continue;
      NV_Ith_S(atol, Plant::kMotors + r * Plant::kRobotStates + j) = angle;
      NV_Ith_S(atol, Plant::kMotors + r * Plant::kRobotStates + 6 + j) = angle / cycle_s;
    }
  for (int k = 0; k < 7; ++k) NV_Ith_S(atol, Plant::kObject + k) = 1e-8;
  for (int k = 7; k < 13; ++k) NV_Ith_S(atol, Plant::kObject + k) = 1e-8 / cycle_s;
  for (int k = 0; k < 6; ++k) NV_Ith_S(atol, Plant::kBristles + k) = 1e-9;
  N_VScale(scale, atol, atol);
  const int flag = ARKStepSVtolerances(mem, rtol, atol);
  N_VDestroy(atol);
  check(flag, "ARKStepSVtolerances");
}

}  // namespace

Integrator::Integrator(const Plant& plant, const std::vector<double>& y0, double rtol) : plant_(&plant) {
  const int n = plant.state_count();
  if (y0.size() != static_cast<std::size_t>(n)) throw std::invalid_argument("plant state size");
  const bool imex = n == Plant::kElasticStates;
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  context_ = ctx;
  N_Vector y = N_VNew_Serial(n, ctx);
  use_plain_vector_ops(y);
  for (int i = 0; i < n; ++i) NV_Ith_S(y, i) = y0[i];
  y_ = y;
  void* mem =
      imex ? ARKStepCreate(rhs_explicit, rhs_implicit, 0.0, y, ctx) : ARKStepCreate(rhs_whole, nullptr, 0.0, y, ctx);
  if (!mem) throw std::runtime_error("ARKODE: ARKStepCreate failed");
  arkode_ = mem;
  set_tolerances(mem, plant, y0.data(), rtol, ctx);
  jacobian_ = new PlantCallbacks{plant_, n, {}, {}, -1, 0, 0};
  check(ARKStepSetUserData(mem, jacobian_), "ARKStepSetUserData");
  if (imex) {
    check(ARKStepSetTableNum(mem, ARKODE_ARK436L2SA_DIRK_6_3_4, ARKODE_ARK436L2SA_ERK_6_3_4), "ARKStepSetTableNum");
    std::vector<bool> positions(n);
    for (int i = 0; i < n; ++i) positions[i] = plant.is_position_row(i);
    SUNNonlinearSolver NLS = make_stage_newton_solver(ctx, y, positions);
    nonlinear_solver_ = NLS;
    check(ARKStepSetNonlinearSolver(mem, NLS), "ARKStepSetNonlinearSolver");
    SUNMatrix A = SUNDenseMatrix(n, n, ctx);
    matrix_ = A;
    SUNLinearSolver LS = make_reduced_newton_solver(ctx, n);
    solver_ = LS;
    static_cast<PlantCallbacks*>(jacobian_)->solver = LS;
    check(ARKStepSetLinearSolver(mem, LS, A), "ARKStepSetLinearSolver");
    check(ARKStepSetLinSysFn(mem, linear_system), "ARKStepSetLinSysFn");
    // The contacts' and Coulomb friction's kinks cost Newton iterations: five allowed. ARKODE's
    // convergence test (0.1) stays: a looser one leaves the stiff rates' stages unconverged, and their
    // error estimate then asks for smaller steps (docs/sil.md).
    check(ARKStepSetMaxNonlinIters(mem, 5), "ARKStepSetMaxNonlinIters");
    // A converged stage's f_I follows from its solution, z = s + γ f_I(z): no evaluation more.
    check(ARKStepSetDeduceImplicitRhs(mem, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
  } else {
    check(ARKStepSetTableNum(mem, ARKODE_DIRK_NONE, ARKODE_CASH_KARP_6_4_5), "ARKStepSetTableNum");
  }
  // A PI step controller without ARKODE's default 1.5 bias on the error estimate: fewer rejected
  // steps where every tick ends a step (docs/sil.md has the comparison).
  check(ARKStepSetAdaptivityMethod(mem, 1, SUNTRUE, SUNFALSE, nullptr), "ARKStepSetAdaptivityMethod");
  check(ARKStepSetErrorBias(mem, 1.0), "ARKStepSetErrorBias");
  // Lagrange interpolation for the root search needs no extra right-hand side at each step's end.
  check(ARKStepSetInterpolantType(mem, ARK_INTERP_LAGRANGE), "ARKStepSetInterpolantType");
  check(ARKStepRootInit(mem, 2, root), "ARKStepRootInit");
  check(ARKStepSetMaxNumSteps(mem, 100000), "ARKStepSetMaxNumSteps");
}

Integrator::~Integrator() {
  delete static_cast<PlantCallbacks*>(jacobian_);
  void* mem = arkode_;
  ARKStepFree(&mem);
  if (solver_) SUNLinSolFree(static_cast<SUNLinearSolver>(solver_));
  if (nonlinear_solver_) SUNNonlinSolFree(static_cast<SUNNonlinearSolver>(nonlinear_solver_));
  if (matrix_) SUNMatDestroy(static_cast<SUNMatrix>(matrix_));
  N_VDestroy(static_cast<N_Vector>(y_));
  SUNContext ctx = static_cast<SUNContext>(context_);
  SUNContext_Free(&ctx);
}

const double* Integrator::state() const {
  return N_VGetArrayPointer(static_cast<N_Vector>(y_));
}

long Integrator::rhs_evaluations() const {
  return static_cast<const PlantCallbacks*>(jacobian_)->evaluations;
}

long Integrator::steps() const {
  long n = 0;
  ARKStepGetNumSteps(arkode_, &n);
  return n;
}

long Integrator::setups() const {
  long n = 0;
  if (solver_) ARKStepGetNumLinSolvSetups(arkode_, &n);
  return n;
}

void Integrator::advance_to(double t_end, std::vector<RootEvent>& events) {
  // The torques jump here: a fresh start at the jump, first trying the whole tick in one step (the
  // error test shortens it where a tick needs more; carried on without a reset, ARKODE would begin
  // each tick with the step that stopped at the last).
  if (t_ > 0) {
    check(ARKStepReset(arkode_, t_, static_cast<N_Vector>(y_)), "ARKStepReset");
    check(ARKStepSetInitStep(arkode_, t_end - t_), "ARKStepSetInitStep");
  }
  check(ARKStepSetStopTime(arkode_, t_end), "ARKStepSetStopTime");
  N_Vector y = static_cast<N_Vector>(y_);
  while (t_ < t_end) {
    realtype t = t_;
    const int flag = ARKStepEvolve(arkode_, t_end, y, &t, ARK_NORMAL);
    check(flag, "ARKStepEvolve");
    t_ = t;
    if (flag == ARK_ROOT_RETURN) {
      int found[2] = {0, 0};
      ARKStepGetRootInfo(arkode_, found);
      for (int i = 0; i < 2; ++i)
        if (found[i]) events.push_back({t_, i, found[i] > 0});  // penetration rising through zero: onset
    }
    if (flag == ARK_TSTOP_RETURN) break;
  }
  t_ = t_end;
}

}  // namespace cograsp::sim
