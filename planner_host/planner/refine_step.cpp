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
  c.arrival.assign(m + 1, {});
  c.arrival[0] = c.entry;
  c.knot[0] = {c.entry.z, c.entry.dz, c.ddz[0]};
  auto step = [&](int k) {
    c.arrival[k + 1] = advance(c.knot[k], c.d[k], c.h);
    if (k + 1 < m) c.knot[k + 1] = {c.arrival[k + 1].z, c.arrival[k + 1].dz, c.ddz[k + 1]};
  };
  for (int k = 0; k < m - 2; ++k) step(k);
  // The arrival's z, z' at knot m are affine in the last two d: responses to a unit of the size
  // Zs / h³ (a unit of 1 would vanish in the rounding of z).
  const double unit = std::max(c.knot[m - 2].z, 1e-300) / (c.h * c.h * c.h);
  auto arrive = [&](double d1, double d2) {
    c.d[m - 2] = d1, c.d[m - 1] = d2;
    step(m - 2);
    step(m - 1);
    return Eigen::Vector2d(c.arrival[m].z, c.arrival[m].dz);
  };
  const Eigen::Vector2d base = arrive(0, 0);
  Eigen::Matrix2d G;
  G.col(0) = (arrive(unit, 0) - base) / unit;
  G.col(1) = (arrive(0, unit) - base) / unit;
  const Eigen::Vector2d x = G.partialPivLu().solve(Eigen::Vector2d(c.exit.z, c.exit.dz) - base);
  arrive(x[0], x[1]);
  c.knot[m] = c.exit;
  c.cubic.clear();
  for (int k = 0; k < m; ++k) c.cubic.push_back(Segment::cubic(c.knot[k], c.arrival[k + 1].z, c.h));
}

double duration(const Chain& c) {
  double t = 0;
  for (const Segment& s : c.cubic) t += s.duration();
  return t;
}

double ddz_variation(const Chain& c) {
  double v = 0;
  for (double d : c.d) v += std::abs(d) * c.h;
  for (int k = 0; k <= c.m(); ++k) v += std::abs(c.jump(k));
  return v;
}

Evaluator::Evaluator(const Problem& problem, bool with_jerk)
    : p(problem),
      jerk(with_jerk),
      n_con(problem.constraint_count(with_jerk)),
      value(n_con),
      limit(n_con),
      other(n_con) {}

void Evaluator::at(const Sample& x, const ZState& s) {
  p.constraint_values(x, s.z, s.dz, s.ddz, jerk, value.data(), limit.data(), other.data());
}

Linearisation linearise(const Chain& c, Evaluator& e) {
  const int N = e.p.N_ch;
  Linearisation L;
  L.n_con = e.n_con;
  L.n_ch = N;
  const std::size_t n = static_cast<std::size_t>(c.m()) * (N + 1) * e.n_con;
  L.g.resize(n);
  L.scale.resize(n);
  L.other_room.resize(n);
  L.grad.resize(n);
  L.grad_other.resize(n);
  for (int k = 0; k < c.m(); ++k)
    for (int cc = 0; cc <= N; ++cc) {
      const Sample& x = e.p.sample(c.first_knot + k, cc);
      const ZState s = c.cubic[k].at(cc * c.h / N);
      e.at(x, s);
      for (int i = 0; i < e.n_con; ++i) {
        L.g[L.at(k, cc, i)] = e.value[i] - e.limit[i];
        L.other_room[L.at(k, cc, i)] = e.value[i] + e.other[i];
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
          L.grad_other[r][j] = (L.other_room[r] - (e.value[i] + e.other[i])) / step[j];
        }
      }
    }
  return L;
}

std::vector<std::pair<std::size_t, double>> violations(const Chain& c, Evaluator& e, const Linearisation& L) {
  std::vector<std::pair<std::size_t, double>> out;
  for (int k = 0; k < c.m(); ++k)
    for (int cc = 0; cc <= e.p.N_ch; ++cc) {
      const ZState s = c.cubic[k].at(cc * c.h / e.p.N_ch);
      if (!(s.z > 0)) {
        out.push_back({L.at(k, cc, 0), INFINITY});
        continue;
      }
      e.at(e.p.sample(c.first_knot + k, cc), s);
      for (int i = 0; i < e.n_con; ++i) {
        const double excess = (e.value[i] - e.limit[i]) / L.scale[L.at(k, cc, i)];
        if (!(excess <= kRounding)) out.push_back({L.at(k, cc, i), excess});
      }
    }
  return out;
}

namespace {

// The step's LP. Columns, scaled by Zs: per knot 1..m-1 the changes of z and z' h, per knot
// 0..m-1 of the z'' h² leaving it, per interval of d h³ and a bound on |d h³|, per knot 0..m a
// bound on its jump of z'' h²; with a movable stop, its a and b, with a movable start its a, b and
// c last (EndLinearisation). Knot 0's z, z' are fixed but for the start's columns, and knot m's
// whole state but for the stop's.
class StepLp {
 public:
  StepLp(const Chain& c, bool movable_exit, bool movable_entry)
      : c_(c), m_(c.m()), Zs_(c.zs()), exit_(movable_exit), entry_(movable_entry) {
    col_lo_.assign(cols(), -COIN_DBL_MAX);
    col_hi_.assign(cols(), COIN_DBL_MAX);
    obj_.assign(cols(), 0.0);
  }
  void trust_region(double rho, double exit_bound, double entry_bound);
  void bound_rates(double rho);
  void objective(const StepRequest& q, int N);
  void chain_rows(const StepRequest& q);
  void constraint_rows(const Linearisation& L, const StepRequest& q);
  // Keys of the ends' rows: after the constraints' (2 × their row), before the chain's.
  void end_rows(const EndLinearisation& end, int (StepLp::*col)(int) const, std::size_t first_key);
  void stop_rows(const StepRequest& q) {
    if (exit_) end_rows(*q.stop, &StepLp::exit_col, SIZE_MAX >> 1);
  }
  void start_rows(const StepRequest& q) {
    if (entry_) end_rows(*q.start, &StepLp::entry_col, (SIZE_MAX >> 1) + (SIZE_MAX >> 2));
  }
  Step solve(WarmStart& warm);
  bool unbounded() const { return unbounded_; }

 private:
  int knot_col(int k, int j) const {
    if (j == 2) return k < m_ ? 2 * (m_ - 1) + k : -1;
    return k >= 1 && k < m_ ? 2 * (k - 1) + j : -1;
  }
  int d_col(int k) const { return 3 * m_ - 2 + k; }
  int abs_d_col(int k) const { return 4 * m_ - 2 + k; }
  int abs_jump_col(int k) const { return 5 * m_ - 2 + k; }
  int chain_cols() const { return 6 * m_ - 1; }
  int exit_col(int j) const { return exit_ ? chain_cols() + j : -1; }                      // j = 0: a, 1: b
  int entry_col(int j) const { return entry_ ? chain_cols() + (exit_ ? 2 : 0) + j : -1; }  // a, b, c
  int cols() const { return chain_cols() + (exit_ ? 2 : 0) + (entry_ ? 3 : 0); }
  // Adds coef times the change of knot k's z (j = 0), z' h (1) or z'' h² (2), scaled by Zs: its
  // column, or at knot 0 the start's a and b.
  void knot_terms(int k, int j, double coef, std::vector<std::pair<int, double>>& out) const;
  // Adds the coefficients of a checkpoint's (Δz, Δz', Δz'') at τ = σ/h in interval k.
  void checkpoint_terms(int k, double tau, const std::array<double, 3>& grad,
                        std::vector<std::pair<int, double>>& out) const;
  void add_row(const std::vector<std::pair<int, double>>& terms, double lo, double hi, std::size_t key);
  void add_abs_rows(int abs_col, const std::vector<std::pair<int, double>>& delta, double now, std::size_t key);

  const Chain& c_;
  int m_;
  double Zs_;
  bool exit_, entry_;
  bool unbounded_ = false;
  double objective_at_zero_ = 0;
  std::vector<double> col_lo_, col_hi_, obj_, row_lo_, row_hi_, values_;
  std::vector<int> row_of_, col_of_;  // the matrix as triplets: appending rows one by one copies it
  std::vector<std::size_t> keys_;     // chain rows: SIZE_MAX - their number; constraints: their row
};

void StepLp::knot_terms(int k, int j, double coef, std::vector<std::pair<int, double>>& out) const {
  if (knot_col(k, j) >= 0) {
    out.push_back({knot_col(k, j), coef});
  } else if (k == 0 && j < 2 && entry_) {  // Δz = a z, Δz' h = a z' h + b Zs
    const ZState& x = c_.entry;
    out.push_back({entry_col(0), coef * (j == 0 ? x.z : x.dz * c_.h) / Zs_});
    if (j == 1) out.push_back({entry_col(1), coef});
  }
}

void StepLp::checkpoint_terms(int k, double tau, const std::array<double, 3>& grad,
                              std::vector<std::pair<int, double>>& out) const {
  const double h = c_.h, gz = grad[0] * Zs_, gd = grad[1] * Zs_ / h, gdd = grad[2] * Zs_ / (h * h);
  const double coef[4] = {gz, gz * tau + gd, gz * tau * tau / 2 + gd * tau + gdd,
                          gz * tau * tau * tau / 6 + gd * tau * tau / 2 + gdd * tau};
  for (int j = 0; j < 3; ++j) knot_terms(k, j, coef[j], out);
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

void StepLp::trust_region(double rho, double exit_bound, double entry_bound) {
  for (int k = 1; k < m_; ++k) {
    col_lo_[knot_col(k, 0)] = -rho * c_.knot[k].z / Zs_;
    col_hi_[knot_col(k, 0)] = rho * c_.knot[k].z / Zs_;
  }
  std::fill(col_lo_.begin() + abs_d_col(0), col_lo_.begin() + chain_cols(), 0.0);  // the bounds on |d| and the jumps
  if (exit_) {
    col_lo_[exit_col(0)] = -exit_bound, col_hi_[exit_col(0)] = exit_bound;
    const double b = exit_bound * c_.exit.z / Zs_;
    col_lo_[exit_col(1)] = -b, col_hi_[exit_col(1)] = b;
  }
  if (entry_) {
    const double room[3] = {entry_bound, entry_bound * (c_.entry.z + std::abs(c_.entry.dz) * c_.h) / Zs_, entry_bound};
    for (int j = 0; j < 3; ++j) col_lo_[entry_col(j)] = -room[j], col_hi_[entry_col(j)] = room[j];
  }
}

// The trust region for z' and z'' at the knots and for d as well, in the scale of z over h: where
// few constraints are held (a cruise far from every limit but the speed's) the LP can trade them
// against each other without bound.
void StepLp::bound_rates(double rho) {
  const double h = c_.h;
  for (int k = 0; k < m_; ++k) {
    const ZState& x = c_.knot[k];
    const double room[3] = {0, rho * (std::abs(x.dz) * h + x.z) / Zs_, rho * (std::abs(x.ddz) * h * h + x.z) / Zs_};
    for (int j = 1; j < 3; ++j)
      if (knot_col(k, j) >= 0) col_lo_[knot_col(k, j)] = -room[j], col_hi_[knot_col(k, j)] = room[j];
    const double dr = rho * (std::abs(c_.d[k]) * h * h * h + x.z) / Zs_;
    col_lo_[d_col(k)] = -dr, col_hi_[d_col(k)] = dr;
  }
}

// The linearised time (trapezoid weights at each interval's checkpoints, d(1/√z)/dz =
// -1/(2 z^1.5)) and the price of the variation of z''.
void StepLp::objective(const StepRequest& q, int N) {
  std::vector<std::pair<int, double>> terms;
  for (int k = 0; k < m_; ++k)
    for (int cc = 0; cc <= N; ++cc) {
      const double z = c_.cubic[k].at(cc * c_.h / N).z, w = (cc == 0 || cc == N ? 0.5 : 1.0) * c_.h / N;
      terms.clear();
      checkpoint_terms(k, static_cast<double>(cc) / N, {-w / (2 * z * std::sqrt(z)) * q.time_weight, 0, 0}, terms);
      for (const auto& [col, v] : terms) obj_[col] += v;
    }
  const double price = q.variation_weight * Zs_ / (c_.h * c_.h);  // per unit of a scaled z'' change
  for (int k = 0; k < m_; ++k) obj_[abs_d_col(k)] = price;
  for (int k = 0; k <= m_; ++k) obj_[abs_jump_col(k)] = price;
  if (exit_)
    for (int j = 0; j < 2; ++j) obj_[exit_col(j)] = q.time_weight * q.stop->dtime[j];
  if (entry_)
    for (int j = 0; j < 3; ++j) obj_[entry_col(j)] = q.time_weight * q.start->dtime[j];
  objective_at_zero_ = q.variation_weight * ddz_variation(c_);
}

void StepLp::add_abs_rows(int abs_col, const std::vector<std::pair<int, double>>& delta, double now, std::size_t key) {
  std::vector<std::pair<int, double>> t{{abs_col, 1.0}};
  for (const auto& [col, v] : delta) t.push_back({col, -v});
  add_row(t, now, COIN_DBL_MAX, key);  // abs >= now + Δ
  for (std::size_t i = 1; i < t.size(); ++i) t[i].second = -t[i].second;
  add_row(t, -now, COIN_DBL_MAX, key - 1);  // abs >= -(now + Δ)
}

// Knot k+1's z and z' follow from knot k and d_k; the bounds on |d| and on the jumps of z''.
void StepLp::chain_rows(const StepRequest& q) {
  const double s3 = c_.h * c_.h * c_.h / Zs_, s2 = c_.h * c_.h / Zs_;
  for (int k = 0; k < m_; ++k) {
    const double rec[2][4] = {{1, 1, 0.5, 1.0 / 6}, {0, 1, 1, 0.5}};
    for (int j = 0; j < 2; ++j) {
      std::vector<std::pair<int, double>> t;
      if (knot_col(k + 1, j) >= 0) t.push_back({knot_col(k + 1, j), 1.0});
      for (int i = 0; i < 3; ++i)
        if (rec[j][i] != 0) knot_terms(k, i, -rec[j][i], t);
      t.push_back({d_col(k), -rec[j][3]});
      // Knot m moves with the exit: a times its z and z' h.
      if (k + 1 == m_ && exit_) t.push_back({exit_col(0), (j == 0 ? c_.exit.z : c_.exit.dz * c_.h) / Zs_});
      add_row(t, 0, 0, SIZE_MAX - 8 * static_cast<std::size_t>(k) - j);
    }
    add_abs_rows(abs_d_col(k), {{d_col(k), 1.0}}, c_.d[k] * s3, SIZE_MAX - 8 * static_cast<std::size_t>(k) - 2);
  }
  // The jump at knot k: the z'' leaving it less the one arriving (that of knot k-1 plus d_{k-1} h).
  for (int k = 0; k <= m_; ++k) {
    std::vector<std::pair<int, double>> delta;
    if (knot_col(k, 2) >= 0) delta.push_back({knot_col(k, 2), 1.0});
    if (k == m_ && exit_) {
      delta.push_back({exit_col(0), c_.exit.ddz * c_.h * c_.h / Zs_});
      delta.push_back({exit_col(1), 1.0});
    }
    if (k > 0) {
      delta.push_back({knot_col(k - 1, 2), -1.0});
      delta.push_back({d_col(k - 1), -1.0});
    } else if (entry_) {  // the z'' the moved start arrives with
      for (int j = 0; j < 3; ++j) delta.push_back({entry_col(j), -q.start->dddz[j]});
    }
    add_abs_rows(abs_jump_col(k), delta, c_.jump(k) * s2, SIZE_MAX - 8 * static_cast<std::size_t>(k) - 4);
  }
}

// A row's room less the margin, or half of it where the room is smaller than two margins.
double inside(double room) {
  return room > 2 * kMargin ? room - kMargin : 0.5 * room;
}

// Both signs of each constraint held, each kept kMargin inside its limit where it has the room and
// tightened by the backoff of a row that failed before.
void StepLp::constraint_rows(const Linearisation& L, const StepRequest& q) {
  std::vector<std::pair<int, double>> terms;
  for (std::size_t row : q.rows) {
    const auto b = q.backoff.find(row);
    const double backoff = b == q.backoff.end() ? 0.0 : b->second, scale = L.scale[row];
    // A held row is near its limit, so the other sign's is more than 1.5 limits away: held where the
    // row once failed (a step that took a joint jerk through zero overshot the other limit).
    const int sides = q.failed && q.failed->count(row) ? 2 : 1;
    for (int side = 0; side < sides; ++side) {
      std::array<double, 3> grad = side ? L.grad_other[row] : L.grad[row];
      for (double& g : grad) g /= scale;
      terms.clear();
      checkpoint_terms(L.interval(row), static_cast<double>(L.checkpoint(row)) / L.n_ch, grad, terms);
      // The current chain holds but for rounding: its room is >= 0.
      const double room = std::max(side ? L.other_room[row] / scale : -L.g[row] / scale, 0.0);
      add_row(terms, -COIN_DBL_MAX, inside(room) - backoff, 2 * row + side);
    }
  }
}

// An end's constraints that use more than 80 % of their limit, in its columns.
void StepLp::end_rows(const EndLinearisation& end, int (StepLp::*col)(int) const, std::size_t first_key) {
  std::vector<std::pair<int, double>> t;
  for (std::size_t i = 0; i < end.g.size(); ++i) {
    if (!(end.g[i] / end.scale[i] > -0.2)) continue;
    const double room = std::max(-end.g[i] / end.scale[i], 0.0);
    t.clear();
    for (int j = 0; j < end.columns; ++j) t.push_back({(this->*col)(j), end.grad[i][j] / end.scale[i]});
    add_row(t, -COIN_DBL_MAX, inside(room), first_key + i);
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
  // The last basis; an end's columns new to it start at a bound, as nonbasic columns do.
  const int exits = exit_ ? 2 : 0, entries = entry_ ? 3 : 0;
  if (warm.columns.size() == static_cast<std::size_t>(chain_cols() + warm.exit_columns + warm.entry_columns) &&
      !warm.columns.empty()) {
    lp.createStatus();
    unsigned char* status = lp.statusArray();
    const auto at_bound = static_cast<unsigned char>(ClpSimplex::atLowerBound);
    std::copy(warm.columns.begin(), warm.columns.begin() + chain_cols(), status);
    for (int j = 0; j < exits; ++j)
      status[exit_col(j)] = warm.exit_columns == exits ? warm.columns[chain_cols() + j] : at_bound;
    for (int j = 0; j < entries; ++j)
      status[entry_col(j)] =
          warm.entry_columns == entries ? warm.columns[chain_cols() + warm.exit_columns + j] : at_bound;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      const auto w = warm.rows.find(keys_[i]);
      status[cols() + i] = w == warm.rows.end() ? static_cast<unsigned char>(ClpSimplex::basic) : w->second;
    }
  }
  lp.dual();
  unbounded_ = lp.status() == 2;  // dual infeasible
  if (lp.status() != 0) return step;
  const unsigned char* status = lp.statusArray();
  warm.columns.assign(status, status + cols());
  warm.exit_columns = exits, warm.entry_columns = entries;
  warm.rows.clear();
  for (std::size_t i = 0; i < keys_.size(); ++i) warm.rows[keys_[i]] = status[cols() + i];
  step.solved = true;
  step.predicted_gain = objective_at_zero_ - lp.objectiveValue();
  const double* x = lp.getColSolution();
  for (int k = 0; k < m_; ++k) step.delta_d.push_back(x[d_col(k)] * Zs_ / (c_.h * c_.h * c_.h));
  for (int k = 0; k < m_; ++k) step.delta_ddz.push_back(x[knot_col(k, 2)] * Zs_ / (c_.h * c_.h));
  if (exit_) step.delta_exit = x[exit_col(0)], step.delta_exit_ddz = x[exit_col(1)];
  if (entry_)
    for (int j = 0; j < 3; ++j) step.delta_entry[j] = x[entry_col(j)];
  return step;
}

}  // namespace

Step solve_step(const Chain& c, const Linearisation& L, const StepRequest& request, WarmStart& warm) {
  StepLp lp(c, request.stop && request.stop->movable, request.start && request.start->movable);
  lp.trust_region(request.rho, request.exit_bound, request.entry_bound);
  lp.objective(request, L.n_ch);
  lp.chain_rows(request);
  lp.constraint_rows(L, request);
  lp.stop_rows(request);
  lp.start_rows(request);
  Step step = lp.solve(warm);
  if (!step.solved && lp.unbounded()) {  // bound the rates as well, and solve again
    lp.bound_rates(request.rho);
    step = lp.solve(warm);
  }
  return step;
}

}  // namespace cograsp::planner::refinement
