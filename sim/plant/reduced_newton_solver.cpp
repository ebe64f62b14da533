#include "sim/plant/reduced_newton_solver.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <new>
#include <utility>
#include <vector>

namespace cograsp::sim {
namespace {

// A row of S that couples to one other row's unknown at most, that one in the core.
struct ChainRow {
  int row = 0;       // in A
  int partner = -1;  // index into Content::core, or -1
  double J_diagonal = 0, J_coupling = 0;
};

struct Content {
  int n = 0;
  // What J gives, sorted once per J (set_newton_jacobian).
  std::vector<int> identity;    // rows x_i = b_i
  std::vector<int> core;        // rows factorised densely
  std::vector<ChainRow> chain;  // rows eliminated ahead of the core
  std::vector<double> J_core;   // J_{core, core}, column-major, |core|²
  std::vector<double> J_chain;  // J_{core, chain}, column-major, |core| × |chain|
  std::vector<int> off_row;     // J_{S, identity}'s nonzeros by column: the row into [core, chain]
  std::vector<double> off_J;    // and the value
  std::vector<int> off_start;   // identity column k is off[off_start[k] … off_start[k + 1])
  // The factorisation for γ (setup); kept while neither J nor γ changes (a tick done in one step
  // asks for the same matrix as the last).
  double gamma = 0, gamma_factored = 0;
  bool factored = false;
  std::vector<double> chain_in_core;  // −γ J_chain
  std::vector<double> chain_diagonal, chain_coupling;
  std::vector<double> lu;  // the Schur complement of the chain rows, factored, |core|²
  // 1 / the chain rows' diagonal and U's: the solves multiply (a division per row stalled them).
  std::vector<double> chain_reciprocal, u_reciprocal;
  std::vector<int> pivot;
  std::vector<double> y;  // core then chain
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

// Identity rows, chain rows (one nonzero of J within S besides the diagonal, in a row that is not a
// chain row itself) and the core.
void sort_rows(Content& c, const double* J) {
  const int n = c.n;
  c.identity.clear(), c.core.clear(), c.chain.clear();
  std::vector<int> coupled;
  for (int i = 0; i < n; ++i) {
    bool zero = true;
    for (int k = 0; k < n && zero; ++k) zero = J[k * n + i] == 0.0;
    (zero ? c.identity : coupled).push_back(i);
  }
  std::vector<int> other(n, -2);  // -2: not a chain candidate, -1: no other column, else that column
  for (int i : coupled) {
    int count = 0, col = -1;
    for (int k : coupled)
      if (k != i && J[k * n + i] != 0.0) ++count, col = k;
    if (count <= 1) other[i] = col;
  }
  const auto chain_row = [&](int i) { return other[i] == -1 || (other[i] >= 0 && other[other[i]] == -2); };
  std::vector<int> core_index(n, -1);
  for (int i : coupled)
    if (!chain_row(i)) core_index[i] = static_cast<int>(c.core.size()), c.core.push_back(i);
  for (int i : coupled) {
    if (!chain_row(i)) continue;
    const int k = other[i];
    c.chain.push_back({i, k < 0 ? -1 : core_index[k], J[i * n + i], k < 0 ? 0.0 : J[k * n + i]});
  }
}

void gather(Content& c, const double* J) {
  const int n = c.n, m = static_cast<int>(c.core.size()), h = static_cast<int>(c.chain.size());
  c.J_core.resize(static_cast<std::size_t>(m) * m), c.J_chain.resize(static_cast<std::size_t>(m) * h);
  for (int col = 0; col < m; ++col)
    for (int row = 0; row < m; ++row) c.J_core[col * m + row] = J[c.core[col] * n + c.core[row]];
  for (int e = 0; e < h; ++e)
    for (int row = 0; row < m; ++row) c.J_chain[e * m + row] = J[c.chain[e].row * n + c.core[row]];
  c.off_row.clear(), c.off_J.clear(), c.off_start.assign(1, 0);
  for (int col : c.identity) {
    const double* Jc = &J[col * n];
    for (int row = 0; row < m + h; ++row) {
      const double v = Jc[row < m ? c.core[row] : c.chain[row - m].row];
      if (v != 0.0) c.off_row.push_back(row), c.off_J.push_back(v);
    }
    c.off_start.push_back(static_cast<int>(c.off_row.size()));
  }
  c.lu.resize(static_cast<std::size_t>(m) * m), c.chain_in_core.resize(c.J_chain.size());
  c.chain_diagonal.resize(h), c.chain_coupling.resize(h), c.chain_reciprocal.resize(h), c.u_reciprocal.resize(m);
  c.pivot.resize(m), c.y.resize(m + h);
}

// LU with partial pivoting of the m×m column-major matrix in place; false if a pivot is zero.
bool factor(std::vector<double>& lu, std::vector<int>& pivot, int m, sunindextype& failed_at) {
  for (int j = 0; j < m; ++j) {
    double* cj = &lu[j * m];
    int p = j;
    for (int r = j + 1; r < m; ++r) p = std::abs(cj[r]) > std::abs(cj[p]) ? r : p;
    pivot[j] = p;
    if (p != j)
      for (int col = 0; col < m; ++col) std::swap(lu[col * m + j], lu[col * m + p]);
    if (cj[j] == 0.0) {
      failed_at = j + 1;
      return false;
    }
    const double inv = 1 / cj[j];
    for (int r = j + 1; r < m; ++r) cj[r] *= inv;
    for (int col = j + 1; col < m; ++col) {
      double* cc = &lu[col * m];
      const double f = cc[j];
      for (int r = j + 1; r < m; ++r) cc[r] -= f * cj[r];
    }
  }
  return true;
}

// A = I − γJ: the chain rows' unknowns eliminated (their block of A is diagonal), the core's Schur
// complement A_cc − A_{c,h} D⁻¹ A_{h,c} factored.
int setup(SUNLinearSolver s, SUNMatrix) {
  Content& c = content(s);
  if (c.factored && c.gamma == c.gamma_factored) return SUNLS_SUCCESS;
  const int m = static_cast<int>(c.core.size()), h = static_cast<int>(c.chain.size());
  const double g = c.gamma;
  c.gamma_factored = g;
  c.last_flag = 0;
  c.factored = false;
  for (int k = 0; k < m * m; ++k) c.lu[k] = -g * c.J_core[k];
  for (int j = 0; j < m; ++j) c.lu[j * m + j] += 1.0;
  for (int e = 0; e < h; ++e) {
    const ChainRow& r = c.chain[e];
    c.chain_diagonal[e] = 1.0 - g * r.J_diagonal;
    c.chain_coupling[e] = -g * r.J_coupling;
    if (c.chain_diagonal[e] == 0.0) {
      c.last_flag = m + e + 1;
      return SUNLS_LUFACT_FAIL;  // recoverable: ARKODE retries a smaller step
    }
    c.chain_reciprocal[e] = 1.0 / c.chain_diagonal[e];
    double* column = c.chain_in_core.data() + e * m;  // the core may be empty (m = 0)
    for (int row = 0; row < m; ++row) column[row] = -g * c.J_chain[e * m + row];
    if (r.partner < 0) continue;
    double* target = &c.lu[r.partner * m];
    const double f = c.chain_coupling[e] * c.chain_reciprocal[e];
    for (int row = 0; row < m; ++row) target[row] -= column[row] * f;
  }
  c.factored = factor(c.lu, c.pivot, m, c.last_flag);
  for (int j = 0; c.factored && j < m; ++j) c.u_reciprocal[j] = 1.0 / c.lu[j * m + j];
  return c.factored ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content& c = content(s);
  if (NV_LENGTH_S(b) != c.n) return SUNLS_ILL_INPUT;
  double* xv = N_VGetArrayPointer(x);
  const double* bv = N_VGetArrayPointer(b);
  const int m = static_cast<int>(c.core.size()), h = static_cast<int>(c.chain.size());
  double* __restrict y = c.y.data();
  const double* __restrict lu = c.lu.data();
  for (int row = 0; row < m; ++row) y[row] = bv[c.core[row]];
  for (int e = 0; e < h; ++e) y[m + e] = bv[c.chain[e].row];
  for (std::size_t k = 0; k < c.identity.size(); ++k) {  // A_{S,S̄} b_S̄ = −γ J_{S,S̄} b_S̄
    const double v = c.gamma_factored * bv[c.identity[k]];
    if (v == 0.0) continue;
    for (int e = c.off_start[k]; e < c.off_start[k + 1]; ++e) y[c.off_row[e]] += c.off_J[e] * v;
  }
  for (int e = 0; e < h; ++e) {  // the chain rows' unknowns out of the core's rows
    const double f = y[m + e] * c.chain_reciprocal[e];
    const double* __restrict column = c.chain_in_core.data() + e * m;
    for (int row = 0; row < m; ++row) y[row] -= column[row] * f;
  }
  for (int j = 0; j < m; ++j) std::swap(y[j], y[c.pivot[j]]);  // P, as the factorisation swapped whole rows
  for (int j = 0; j < m; ++j) {                                // L
    const double* __restrict cj = lu + j * m;
    const double yj = y[j];
    for (int r = j + 1; r < m; ++r) y[r] -= cj[r] * yj;
  }
  for (int j = m - 1; j >= 0; --j) {  // U
    const double* __restrict cj = lu + j * m;
    const double yj = y[j] * c.u_reciprocal[j];
    y[j] = yj;
    for (int r = 0; r < j; ++r) y[r] -= cj[r] * yj;
  }
  for (int e = 0; e < h; ++e) {  // back into the chain rows
    const ChainRow& r = c.chain[e];
    y[m + e] = (y[m + e] - (r.partner < 0 ? 0.0 : c.chain_coupling[e] * y[r.partner])) * c.chain_reciprocal[e];
  }
  for (int col : c.identity) xv[col] = bv[col];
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
  auto* c = new Content{};
  c->n = n;
  s->content = c;
  const std::vector<double> zero(static_cast<std::size_t>(n) * n, 0.0);
  set_newton_jacobian(s, zero.data());  // A = I until a Jacobian comes
  return s;
}

void set_newton_jacobian(SUNLinearSolver s, const double* J) {
  Content& c = content(s);
  sort_rows(c, J);
  gather(c, J);
  c.factored = false;
}

void set_newton_gamma(SUNLinearSolver s, double gamma) {
  content(s).gamma = gamma;
}

}  // namespace cograsp::sim
