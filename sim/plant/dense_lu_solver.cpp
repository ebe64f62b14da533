#include "sim/plant/dense_lu_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <new>

#include "sim/plant/dense_lu.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {
namespace {

template <int N>
struct Content {
  DenseLu<N> lu;
  sunindextype last_flag = 0;
};

template <int N>
Content<N>& content(SUNLinearSolver s) {
  return *static_cast<Content<N>*>(s->content);
}

SUNLinearSolver_Type type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;  // so CVODE rescales the solution when γ has changed since setup
}

SUNLinearSolver_ID id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}

int initialize(SUNLinearSolver) {
  return SUNLS_SUCCESS;
}

template <int N>
int setup(SUNLinearSolver s, SUNMatrix A) {
  if (SUNDenseMatrix_Rows(A) != N || SUNDenseMatrix_Columns(A) != N) return SUNLS_ILL_INPUT;
  Content<N>& c = content<N>(s);
  const bool regular = c.lu.factor(SUNDenseMatrix_Data(A));  // column-major, as DenseLu expects
  c.last_flag = regular ? 0 : 1;
  return regular ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;  // recoverable: CVODE retries a smaller step
}

template <int N>
int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  if (NV_LENGTH_S(b) != N) return SUNLS_ILL_INPUT;
  double* xv = N_VGetArrayPointer(x);
  const double* bv = N_VGetArrayPointer(b);
  for (int i = 0; i < N; ++i) xv[i] = bv[i];
  content<N>(s).lu.solve(xv);
  return SUNLS_SUCCESS;
}

template <int N>
sunindextype last_flag(SUNLinearSolver s) {
  return content<N>(s).last_flag;
}

template <int N>
int free_solver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content<N>*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

template <int N>
SUNLinearSolver make_dense_lu_solver(SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) throw std::bad_alloc();
  s->ops->gettype = type;
  s->ops->getid = id;
  s->ops->initialize = initialize;
  s->ops->setup = setup<N>;
  s->ops->solve = solve<N>;
  s->ops->lastflag = last_flag<N>;
  s->ops->free = free_solver<N>;
  s->content = new Content<N>();
  return s;
}

template SUNLinearSolver make_dense_lu_solver<Plant::kRigidStates>(SUNContext);
template SUNLinearSolver make_dense_lu_solver<Plant::kElasticStates>(SUNContext);

}  // namespace cograsp::sim
