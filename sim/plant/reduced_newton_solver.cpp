#include "sim/plant/reduced_newton_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <new>
#include <utility>
#include <vector>

namespace cograsp::sim {
namespace {

struct Content {
  int n = 0;
  std::vector<int> coupled, identity;  // S and its complement
  std::vector<double> lu;              // A_SS factored, column-major, |S|²
  std::vector<int> pivot;
  std::vector<double> off;  // A_{S,S̄}, column-major, |S| × |S̄|
  std::vector<double> rhs;
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver s) {
  return *static_cast<Content*>(s->content);
}

SUNLinearSolver_Type type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;  // so ARKODE rescales the solution when γ has changed since setup
}

SUNLinearSolver_ID id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}

int initialize(SUNLinearSolver) {
  return SUNLS_SUCCESS;
}

bool identity_row(const double* a, int n, int i) {
  for (int c = 0; c < n; ++c)
    if (a[c * n + i] != (c == i ? 1.0 : 0.0)) return false;
  return true;
}

// Splits the rows into S and S̄, copies A_SS and A_{S,S̄}, and factors A_SS = P⁻¹ L U.
int setup(SUNLinearSolver s, SUNMatrix A) {
  Content& c = content(s);
  const int n = c.n;
  if (SUNDenseMatrix_Rows(A) != n || SUNDenseMatrix_Columns(A) != n) return SUNLS_ILL_INPUT;
  const double* a = SUNDenseMatrix_Data(A);
  c.coupled.clear(), c.identity.clear();
  for (int i = 0; i < n; ++i) (identity_row(a, n, i) ? c.identity : c.coupled).push_back(i);
  const int m = static_cast<int>(c.coupled.size()), k = static_cast<int>(c.identity.size());
  c.lu.resize(static_cast<std::size_t>(m) * m), c.off.resize(static_cast<std::size_t>(m) * k);
  c.pivot.resize(m), c.rhs.resize(m);
  for (int col = 0; col < m; ++col)
    for (int row = 0; row < m; ++row) c.lu[col * m + row] = a[c.coupled[col] * n + c.coupled[row]];
  for (int col = 0; col < k; ++col)
    for (int row = 0; row < m; ++row) c.off[col * m + row] = a[c.identity[col] * n + c.coupled[row]];
  c.last_flag = 0;
  for (int j = 0; j < m; ++j) {
    double* cj = &c.lu[j * m];
    int p = j;
    for (int r = j + 1; r < m; ++r) p = std::abs(cj[r]) > std::abs(cj[p]) ? r : p;
    c.pivot[j] = p;
    if (p != j)
      for (int col = 0; col < m; ++col) std::swap(c.lu[col * m + j], c.lu[col * m + p]);
    if (cj[j] == 0.0) {
      c.last_flag = j + 1;
      return SUNLS_LUFACT_FAIL;  // recoverable: ARKODE retries a smaller step
    }
    const double inv = 1 / cj[j];
    for (int r = j + 1; r < m; ++r) cj[r] *= inv;
    for (int col = j + 1; col < m; ++col) {
      double* cc = &c.lu[col * m];
      const double f = cc[j];
      for (int r = j + 1; r < m; ++r) cc[r] -= f * cj[r];
    }
  }
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content& c = content(s);
  if (NV_LENGTH_S(b) != c.n) return SUNLS_ILL_INPUT;
  double* xv = N_VGetArrayPointer(x);
  const double* bv = N_VGetArrayPointer(b);
  const int m = static_cast<int>(c.coupled.size()), k = static_cast<int>(c.identity.size());
  for (int row = 0; row < m; ++row) c.rhs[row] = bv[c.coupled[row]];
  for (int col = 0; col < k; ++col) {
    const double v = bv[c.identity[col]];
    const double* oc = &c.off[col * m];
    for (int row = 0; row < m; ++row) c.rhs[row] -= oc[row] * v;
  }
  double* y = c.rhs.data();
  for (int j = 0; j < m; ++j) std::swap(y[j], y[c.pivot[j]]);  // P, as the factorisation swapped whole rows
  for (int j = 0; j < m; ++j) {                                // L
    const double* cj = &c.lu[j * m];
    for (int r = j + 1; r < m; ++r) y[r] -= cj[r] * y[j];
  }
  for (int j = m - 1; j >= 0; --j) {  // U
    const double* cj = &c.lu[j * m];
    y[j] /= cj[j];
    for (int r = 0; r < j; ++r) y[r] -= cj[r] * y[j];
  }
  for (int col = 0; col < k; ++col) xv[c.identity[col]] = bv[c.identity[col]];
  for (int row = 0; row < m; ++row) xv[c.coupled[row]] = y[row];
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver s) {
  return content(s).last_flag;
}

int free_solver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_reduced_newton_solver(SUNContext context, int n) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) throw std::bad_alloc();
  s->ops->gettype = type;
  s->ops->getid = id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  s->content = new Content{n, {}, {}, {}, {}, {}, {}, 0};
  return s;
}

}  // namespace cograsp::sim
