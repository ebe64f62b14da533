#include "planner_host/planner/refine_step.hpp"

#include <coin/ClpSimplex.hpp>
#include <coin/CoinPackedMatrix.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cograsp::planner::refinement {
namespace {

ZState advance(const ZState& x, double d, double sigma) {
  return {x.z + sigma * (x.dz + sigma * (0.5 * x.ddz + sigma * d / 6)), x.dz + sigma * (x.ddz + 0.5 * sigma * d),
          x.ddz + sigma * d};
}

// Every linearised constraint is kept this far (in its limit's scale) inside its limit where it has
// the room: the LP's own tolerance is 1e-7.
constexpr double kMargin = 1e-6;

}  // namespace

double Chain::zs() const {
  double z = 0;
  for (const ZState& x : knot) z = std::max(z, x.z);
  return z;
}

void rebuild(Chain& c) {
  const int m = c.m();
  c.knot.assign(m + 1, {});
  c.knot[0] = c.entry;
  for (int k = 0; k < m - 3; ++k) c.knot[k + 1] = advance(c.knot[k], c.d[k], c.h);
  auto run = [&](const double* d, ZState x) {
    for (int k = 0; k < 3; ++k) x = advance(x, d[k], c.h);
    return x;
  };
  const double none[3] = {0, 0, 0};
  const ZState base = run(none, c.knot[m - 3]);
  Eigen::Matrix3d G;
  for (int i = 0; i < 3; ++i) {
    double unit[3] = {0, 0, 0};
    unit[i] = 1;
    const ZState r = run(unit, ZState{});
    G.col(i) << r.z, r.dz, r.ddz;
  }
  const Eigen::Vector3d x =
      G.partialPivLu().solve(Eigen::Vector3d(c.exit.z - base.z, c.exit.dz - base.dz, c.exit.ddz - base.ddz));
  for (int i = 0; i < 3; ++i) c.d[m - 3 + i] = x[i];
  for (int k = m - 3; k < m; ++k) c.knot[k + 1] = advance(c.knot[k], c.d[k], c.h);
  c.cubic.clear();
  for (int k = 0; k < m; ++k) c.cubic.push_back(Segment::cubic(c.knot[k], c.knot[k + 1].z, c.h));
}

double duration(const Chain& c) {
  double t = 0;
  for (const Segment& s : c.cubic) t += s.duration();
  return t;
}

double ddz_variation(const Chain& c) {
  double v = 0;
  for (double d : c.d) v += std::abs(d) * c.h;
  return v;
}

Evaluator::Evaluator(const Problem& problem, bool with_jerk)
    : p(problem), jerk(with_jerk), n_con(problem.constraint_count(with_jerk)), value(n_con), limit(n_con) {}

void Evaluator::at(const Sample& x, const ZState& s) {
  p.constraint_values(x, s.z, s.dz, s.ddz, jerk, value.data(), limit.data());
}

Linearisation linearise(const Chain& c, Evaluator& e) {
  const int N = e.p.N_ch;
  Linearisation L;
  L.n_con = e.n_con;
  L.n_ch = N;
  const std::size_t n = static_cast<std::size_t>(c.m()) * N * e.n_con;
  L.g.resize(n);
  L.scale.resize(n);
  L.grad.resize(n);
  for (int k = 0; k < c.m(); ++k)
    for (int cc = 1; cc <= N; ++cc) {
      const Sample& x = e.p.sample(c.first_knot + k, cc);
      const ZState s = c.cubic[k].at(cc * c.h / N);
      e.at(x, s);
      for (int i = 0; i < e.n_con; ++i) {
        L.g[L.at(k, cc, i)] = e.value[i] - e.limit[i];
        L.scale[L.at(k, cc, i)] = std::max(std::abs(e.limit[i]), 1e-9);
      }
      // Steps of 1e-7 of each quantity's own scale: the constraints are smooth near their limits.
      const double step[3] = {1e-7 * s.z, 1e-7 * (std::abs(s.dz) + s.z / c.h),
                              1e-7 * (std::abs(s.ddz) + s.z / (c.h * c.h))};
      for (int j = 0; j < 3; ++j) {
        ZState t = s;
        (j == 0 ? t.z : j == 1 ? t.dz : t.ddz) += step[j];
        e.at(x, t);
        for (int i = 0; i < e.n_con; ++i) {
          const std::size_t r = L.at(k, cc, i);
          L.grad[r][j] = ((e.value[i] - e.limit[i]) - L.g[r]) / step[j];
        }
      }
    }
  return L;
}

std::vector<std::pair<std::size_t, double>> violations(const Chain& c, Evaluator& e, const Linearisation& L) {
  std::vector<std::pair<std::size_t, double>> out;
  for (int k = 0; k < c.m(); ++k)
    for (int cc = 1; cc <= e.p.N_ch; ++cc) {
      const ZState s = c.cubic[k].at(cc * c.h / e.p.N_ch);
      if (!(s.z > 0)) {
        out.push_back({L.at(k, cc, 0), INFINITY});
        continue;
      }
      e.at(e.p.sample(c.first_knot + k, cc), s);
      for (int i = 0; i < e.n_con; ++i)
        if (!(e.value[i] <= e.limit[i]))
          out.push_back({L.at(k, cc, i), (e.value[i] - e.limit[i]) / L.scale[L.at(k, cc, i)]});
    }
  return out;
}

namespace {

// The step's LP. Columns, scaled by Zs: per knot 1..m the changes of z, z' h, z'' h² (knot m
// fixed: the stop continues it), per interval the change of d h³ and a bound on |d h³|.
class StepLp {
 public:
  StepLp(const Chain& c) : c_(c), m_(c.m()), Zs_(c.zs()) {
    col_lo_.assign(cols(), -COIN_DBL_MAX);
    col_hi_.assign(cols(), COIN_DBL_MAX);
    obj_.assign(cols(), 0.0);
  }
  void trust_region(double rho);
  void objective(const StepRequest& q, int N);
  void chain_rows();
  void constraint_rows(const Linearisation& L, const StepRequest& q);
  Step solve(WarmStart& warm);

 private:
  int knot_col(int k, int j) const { return k == 0 ? -1 : 3 * (k - 1) + j; }
  int d_col(int k) const { return 3 * m_ + k; }
  int abs_col(int k) const { return 4 * m_ + k; }
  int cols() const { return 5 * m_; }
  // Adds the coefficients of a checkpoint's (Δz, Δz', Δz'') at τ = σ/h in interval k.
  void checkpoint_terms(int k, double tau, const std::array<double, 3>& grad,
                        std::vector<std::pair<int, double>>& out) const;
  void add_row(const std::vector<std::pair<int, double>>& terms, double lo, double hi, std::size_t key);

  const Chain& c_;
  int m_;
  double Zs_;
  double objective_at_zero_ = 0;
  std::vector<double> col_lo_, col_hi_, obj_, row_lo_, row_hi_, values_;
  std::vector<int> row_of_, col_of_;  // the matrix as triplets: appending rows one by one copies it
  std::vector<std::size_t> keys_;     // chain rows: SIZE_MAX - their number; constraints: their row
};

void StepLp::checkpoint_terms(int k, double tau, const std::array<double, 3>& grad,
                              std::vector<std::pair<int, double>>& out) const {
  const double h = c_.h, gz = grad[0] * Zs_, gd = grad[1] * Zs_ / h, gdd = grad[2] * Zs_ / (h * h);
  const double coef[4] = {gz, gz * tau + gd, gz * tau * tau / 2 + gd * tau + gdd,
                          gz * tau * tau * tau / 6 + gd * tau * tau / 2 + gdd * tau};
  for (int j = 0; j < 3; ++j)
    if (knot_col(k, j) >= 0) out.push_back({knot_col(k, j), coef[j]});
  out.push_back({d_col(k), coef[3]});
}

void StepLp::add_row(const std::vector<std::pair<int, double>>& terms, double lo, double hi, std::size_t key) {
  for (const auto& [col, v] : terms) {
    row_of_.push_back(static_cast<int>(row_lo_.size()));
    col_of_.push_back(col);
    values_.push_back(v);
  }
  row_lo_.push_back(lo);
  row_hi_.push_back(hi);
  keys_.push_back(key);
}

void StepLp::trust_region(double rho) {
  for (int k = 1; k <= m_; ++k) {
    const double r = k == m_ ? 0 : rho * c_.knot[k].z / Zs_;
    for (int j = 0; j < 3; ++j)
      if (j == 0 || k == m_) {
        col_lo_[knot_col(k, j)] = -r;
        col_hi_[knot_col(k, j)] = r;
      }
  }
  for (int k = 0; k < m_; ++k) col_lo_[abs_col(k)] = 0;
}

// The linearised time (trapezoid weights at the checkpoints, d(1/√z)/dz = -1/(2 z^1.5)) and the
// price of the variation of z''.
void StepLp::objective(const StepRequest& q, int N) {
  std::vector<std::pair<int, double>> terms;
  for (int k = 0; k < m_; ++k)
    for (int cc = 1; cc <= N; ++cc) {
      const double z = c_.cubic[k].at(cc * c_.h / N).z, w = (cc == N && k == m_ - 1 ? 0.5 : 1.0) * c_.h / N;
      terms.clear();
      checkpoint_terms(k, static_cast<double>(cc) / N, {-w / (2 * z * std::sqrt(z)) * q.time_weight, 0, 0}, terms);
      for (const auto& [col, v] : terms) obj_[col] += v;
    }
  for (int k = 0; k < m_; ++k) {
    obj_[abs_col(k)] = q.variation_weight * Zs_ / (c_.h * c_.h);  // |d| h = |d h³| Zs / h² per unit
    objective_at_zero_ += q.variation_weight * std::abs(c_.d[k]) * c_.h;
  }
}

// Knot k+1 follows from knot k and d_k; |d_k| below its bound column.
void StepLp::chain_rows() {
  const double rec[3][4] = {{1, 1, 0.5, 1.0 / 6}, {0, 1, 1, 0.5}, {0, 0, 1, 1}};
  for (int k = 0; k < m_; ++k) {
    for (int j = 0; j < 3; ++j) {
      std::vector<std::pair<int, double>> t{{knot_col(k + 1, j), 1.0}};
      for (int i = 0; i < 3; ++i)
        if (knot_col(k, i) >= 0 && rec[j][i] != 0) t.push_back({knot_col(k, i), -rec[j][i]});
      t.push_back({d_col(k), -rec[j][3]});
      add_row(t, 0, 0, SIZE_MAX - (5 * k + j));
    }
    const double d0 = c_.d[k] * c_.h * c_.h * c_.h / Zs_;
    add_row({{abs_col(k), 1.0}, {d_col(k), -1.0}}, d0, COIN_DBL_MAX, SIZE_MAX - (5 * k + 3));
    add_row({{abs_col(k), 1.0}, {d_col(k), 1.0}}, -d0, COIN_DBL_MAX, SIZE_MAX - (5 * k + 4));
  }
}

void StepLp::constraint_rows(const Linearisation& L, const StepRequest& q) {
  std::vector<std::pair<int, double>> terms;
  for (std::size_t row : q.rows) {
    std::array<double, 3> grad = L.grad[row];
    for (double& g : grad) g /= L.scale[row];
    terms.clear();
    checkpoint_terms(L.interval(row), static_cast<double>(L.checkpoint(row)) / L.n_ch, grad, terms);
    const auto b = q.backoff.find(row);
    const double room = -L.g[row] / L.scale[row];  // >= 0: the current chain holds
    add_row(terms, -COIN_DBL_MAX,
            (room > 2 * kMargin ? room - kMargin : 0.5 * room) - (b == q.backoff.end() ? 0.0 : b->second), row);
  }
}

Step StepLp::solve(WarmStart& warm) {
  Step step;
  step.rows = static_cast<int>(row_lo_.size());
  const CoinPackedMatrix A(false, row_of_.data(), col_of_.data(), values_.data(),
                           static_cast<CoinBigIndex>(values_.size()));
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(A, col_lo_.data(), col_hi_.data(), obj_.data(), row_lo_.data(), row_hi_.data());
  if (!warm.columns.empty()) {
    lp.createStatus();
    unsigned char* status = lp.statusArray();
    std::copy(warm.columns.begin(), warm.columns.end(), status);
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      const auto w = warm.rows.find(keys_[i]);
      status[cols() + i] = w == warm.rows.end() ? static_cast<unsigned char>(ClpSimplex::basic) : w->second;
    }
  }
  lp.dual();
  if (lp.status() != 0) return step;
  const unsigned char* status = lp.statusArray();
  warm.columns.assign(status, status + cols());
  warm.rows.clear();
  for (std::size_t i = 0; i < keys_.size(); ++i) warm.rows[keys_[i]] = status[cols() + i];
  step.solved = true;
  step.predicted_gain = objective_at_zero_ - lp.objectiveValue();
  const double* x = lp.getColSolution();
  for (int k = 0; k < m_; ++k) step.delta_d.push_back(x[d_col(k)] * Zs_ / (c_.h * c_.h * c_.h));
  return step;
}

}  // namespace

Step solve_step(const Chain& c, const Linearisation& L, const StepRequest& request, WarmStart& warm) {
  StepLp lp(c);
  lp.trust_region(request.rho);
  lp.objective(request, L.n_ch);
  lp.chain_rows();
  lp.constraint_rows(L, request);
  return lp.solve(warm);
}

}  // namespace cograsp::planner::refinement
