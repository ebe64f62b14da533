#include "sim/plant/reduced_newton_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <new>
#include <utility>
#include <vector>

namespace cograsp::sim {
namespace {

// A row of A_SS that couples to one other row's unknown at most (the rotors: B θ'' sees θ' and q').
struct ChainRow {
  int row = 0;          // in A
  int partner = -1;     // index into Content::core, or -1
  double diagonal = 0;  // a_ii
  double coupling = 0;  // a_{i, partner}
};

struct Content {
  int n = 0;
  std::vector<int> identity;          // S̄: x_i = b_i
  std::vector<int> core;              // the rows of S factorised densely
  std::vector<ChainRow> chain;        // the rows of S eliminated ahead of it
  std::vector<double> chain_in_core;  // A_{core, chain}, column-major, |core| × |chain|
  std::vector<double> lu;             // the Schur complement of the chain rows, factored, |core|²
  std::vector<int> pivot;
  struct Entry {
    int row;  // A_{S,S̄}'s nonzeros by column of S̄: the row into S (core first, then chain)
    double a;
  };
  std::vector<Entry> off;
  std::vector<int> off_start;  // column k of A_{S,S̄} is off[off_start[k] … off_start[k + 1])
  std::vector<double> y;       // core then chain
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

// Splits the rows into S̄ (identity), the chain rows and the core of S, and copies what each needs.
void partition(Content& c, const double* a) {
  const int n = c.n;
  c.identity.clear(), c.core.clear(), c.chain.clear();
  std::vector<int> coupled;
  for (int i = 0; i < n; ++i) (identity_row(a, n, i) ? c.identity : coupled).push_back(i);
  // A chain row has one nonzero within S besides its diagonal, and no other chain row needs it.
  std::vector<int> other(n, -2);  // -2: not a chain candidate, -1: none, else the other column
  for (int i : coupled) {
    int count = 0, col = -1;
    for (int k : coupled)
      if (k != i && a[k * n + i] != 0.0) ++count, col = k;
    if (count <= 1 && a[i * n + i] != 0.0) other[i] = col;
  }
  std::vector<int> core_index(n, -1);
  for (int i : coupled) {
    const bool chain = other[i] != -2 && (other[i] < 0 || other[other[i]] == -2);
    if (!chain) core_index[i] = static_cast<int>(c.core.size()), c.core.push_back(i);
  }
  for (int i : coupled)
    if (core_index[i] < 0) {
      // A chain row's own column is needed by core rows only: no other chain row refers to it.
      c.chain.push_back(
          {i, other[i] < 0 ? -1 : core_index[other[i]], a[i * n + i], other[i] < 0 ? 0.0 : a[other[i] * n + i]});
    }
}

// A_SS = [core, chain] ordered; the chain rows' unknowns are eliminated first (their block of A is
// diagonal), which leaves the Schur complement A_cc − A_{c,h} D⁻¹ A_{h,c} of the core to factor
// with partial pivoting.
int setup(SUNLinearSolver s, SUNMatrix A) {
  Content& c = content(s);
  const int n = c.n;
  if (SUNDenseMatrix_Rows(A) != n || SUNDenseMatrix_Columns(A) != n) return SUNLS_ILL_INPUT;
  const double* a = SUNDenseMatrix_Data(A);
  partition(c, a);
  const int m = static_cast<int>(c.core.size()), h = static_cast<int>(c.chain.size());
  c.lu.assign(static_cast<std::size_t>(m) * m, 0.0), c.chain_in_core.assign(static_cast<std::size_t>(m) * h, 0.0);
  c.pivot.resize(m), c.y.resize(m + h);
  for (int col = 0; col < m; ++col)
    for (int row = 0; row < m; ++row) c.lu[col * m + row] = a[c.core[col] * n + c.core[row]];
  for (int e = 0; e < h; ++e) {
    const ChainRow& r = c.chain[e];
    double* column = &c.chain_in_core[e * m];
    for (int row = 0; row < m; ++row) column[row] = a[r.row * n + c.core[row]];
    if (r.partner < 0) continue;
    double* target = &c.lu[r.partner * m];
    const double f = r.coupling / r.diagonal;
    for (int row = 0; row < m; ++row) target[row] -= column[row] * f;
  }
  c.off.clear(), c.off_start.assign(1, 0);
  for (int col : c.identity) {
    const double* ac = &a[col * n];
    for (int row = 0; row < m; ++row)
      if (ac[c.core[row]] != 0.0) c.off.push_back({row, ac[c.core[row]]});
    for (int e = 0; e < h; ++e)
      if (ac[c.chain[e].row] != 0.0) c.off.push_back({m + e, ac[c.chain[e].row]});
    c.off_start.push_back(static_cast<int>(c.off.size()));
  }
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
  const int m = static_cast<int>(c.core.size()), h = static_cast<int>(c.chain.size());
  double* y = c.y.data();
  for (int row = 0; row < m; ++row) y[row] = bv[c.core[row]];
  for (int e = 0; e < h; ++e) y[m + e] = bv[c.chain[e].row];
  for (std::size_t k = 0; k < c.identity.size(); ++k) {
    const double v = bv[c.identity[k]];  // zero once a stage's positions are set (plant.hpp)
    if (v == 0.0) continue;
    for (int e = c.off_start[k]; e < c.off_start[k + 1]; ++e) y[c.off[e].row] -= c.off[e].a * v;
  }
  for (int e = 0; e < h; ++e) {  // the chain rows' unknowns out of the core's rows
    const double f = y[m + e] / c.chain[e].diagonal;
    const double* column = &c.chain_in_core[e * m];
    for (int row = 0; row < m; ++row) y[row] -= column[row] * f;
  }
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
  for (int e = 0; e < h; ++e) {  // back into the chain rows
    const ChainRow& r = c.chain[e];
    y[m + e] = (y[m + e] - (r.partner < 0 ? 0.0 : r.coupling * y[r.partner])) / r.diagonal;
  }
  for (int col = 0; col < static_cast<int>(c.identity.size()); ++col) xv[c.identity[col]] = bv[c.identity[col]];
  for (int row = 0; row < m; ++row) xv[c.core[row]] = y[row];
  for (int e = 0; e < h; ++e) xv[c.chain[e].row] = y[m + e];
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
  s->content = new Content{};
  static_cast<Content*>(s->content)->n = n;
  return s;
}

}  // namespace cograsp::sim
