#include "planner_host/planner/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "planner_host/planner/refine_step.hpp"
#include "planner_host/planner/segment_check.hpp"

namespace cograsp::planner {
namespace {

using refinement::Chain;

// A step that the LP says gains less than this (relative to t_e) ends the refinement.
constexpr double kConverged = 1e-7;
// Tries per step: each one tightens the constraints the candidate before it violated.
constexpr int kTries = 6;

// The cubics of the DP3 profile between its start and its stop, as a chain; empty when there are
// fewer than four. A braking stop's cubic spans whole grid intervals before its final jerk phase
// (13 on a torque-limited line of the jerk-never-active study): those join the chain as cubics, so
// that the braking is refined too, and `tail` keeps the rest of the stop.
Chain chain_of(const Problem& p, const SpeedProfile& dp3, std::size_t& first, std::size_t& last, Segment& tail) {
  const std::size_t n = dp3.segments.size();
  first = 0;
  while (first < n && dp3.segments[first].shape() != Segment::Shape::polynomial) ++first;
  last = first;
  while (last < n && dp3.segments[last].shape() == Segment::Shape::polynomial) ++last;
  Chain c;
  c.h = p.h();
  for (std::size_t k = first; k < last; ++k) {
    const Segment& s = dp3.segments[k];
    c.d.push_back((s.at(c.h).ddz - s.at(0).ddz) / c.h);
    c.ddz.push_back(s.at(0).ddz);
  }
  if (last < n) {
    const Segment& stop = dp3.segments[last];
    tail = stop;
    const bool braking = stop.shape() == Segment::Shape::stop && !stop.cruising() && stop.junction() > 0;
    const int whole = braking ? std::min(static_cast<int>(std::floor(stop.junction() / c.h * (1 + 1e-12))),
                                         static_cast<int>(std::lround(stop.length() / c.h)) - 1)
                              : 0;
    // Only intervals that keep at least a quarter of their z: eight Gauss points then meet a cubic's
    // time to 5e-9 (z linear to a quarter: its root a third of an interval away). Nearer rest the
    // time needs the stop's own integration (over the whole of a stop they are 30 % short).
    int taken = 0;
    for (; taken < whole; ++taken) {
      const ZState a = stop.at(taken * c.h), b = stop.at((taken + 1) * c.h);
      if (!(b.z >= 0.25 * a.z)) break;
      c.d.push_back((b.ddz - a.ddz) / c.h);
      c.ddz.push_back(a.ddz);
    }
    if (taken > 0) tail = stop.braking_tail(taken * c.h);
  }
  if (c.m() < 4) return Chain{};
  c.first_knot = static_cast<int>(std::lround(dp3.segment_start[first] / c.h));
  c.entry = dp3.segments[first].at(0);
  c.exit = last < n ? tail.at(0) : dp3.segments[last - 1].end();
  rebuild(c);
  return c;
}

// The state of the sequential LP: the current chain, its merit, the trust region and the rows that
// once failed (kept in every later LP).
struct Search {
  Chain chain;
  Segment tail;                            // the rest of the stop after the chain
  double tail_time = 0;                    // its duration
  int tail_knot = 0, tail_intervals = 0;   // where it begins, the grid intervals it spans
  bool movable_exit = false;               // the LP may move the stop's entry (StopLinearisation)
  double tail_time_dp3 = 0;                // DP3's stop after the chain
  double merit = 0, rho = 0.2, t_dp3 = 0;  // t_dp3: DP3's chain
  double variation_price = 0;              // the merit's weight on ddz_variation (refine_profile)
  std::set<std::size_t> forced;
  std::optional<refinement::Linearisation> linearised;  // of `chain`, until a step is taken
  refinement::WarmStart warm;
  bool converged = false;
};

// The merit of chain c followed by a stop of tail_time.
double merit_of(const Search& s, const Chain& c, double tail_time) {
  return (duration(c) + tail_time - s.tail_time_dp3) / s.t_dp3 + s.variation_price * ddz_variation(c);
}

// The chain's exit moved by a and b (StopLinearisation).
ZState moved_exit(const Chain& c, double a, double b) {
  const ZState& x = c.exit;
  return {x.z * (1 + a), x.dz * (1 + a), x.ddz * (1 + a) + b * c.zs() / (c.h * c.h)};
}

// The stop made again from the moved exit; false where no such stop exists.
bool moved_stop(const Search& s, double a, double b, Segment& out) {
  return s.tail.stop_from(moved_exit(s.chain, a, b), out);
}

// The stop's time and constraints at its checkpoints (short of its rest point, which
// segment_feasible checks on every candidate) against a and b, by forward differences.
refinement::StopLinearisation linearise_stop(const Search& s, refinement::Evaluator& e) {
  refinement::StopLinearisation L;
  constexpr double kStep = 1e-6;
  Segment moved[2];
  if (!s.movable_exit || !moved_stop(s, kStep, 0, moved[0]) || !moved_stop(s, 0, kStep, moved[1])) return L;
  L.movable = true;
  for (int j = 0; j < 2; ++j) L.dtime[j] = (moved[j].duration() - s.tail_time) / kStep;
  const int N = e.p.N_ch;
  const double h = s.chain.h;
  for (int k = 0; k < s.tail_intervals; ++k)
    for (int c = 0; c <= N; ++c) {
      // Every fifth checkpoint, as rows_to_hold takes the chain's: segment_feasible checks them all.
      const double sigma = k * h + c * h / N;
      if (!(sigma < s.tail.length() - 1e-9 * h) || (c % 5 != 0 && c != N)) continue;
      const Sample& x = e.p.sample(s.tail_knot + k, c);
      e.at(x, s.tail.at(sigma));
      const std::vector<double> value = e.value, limit = e.limit;
      const std::size_t first = L.g.size();
      for (int i = 0; i < e.n_con; ++i) {
        L.g.push_back(value[i] - limit[i]);
        L.scale.push_back(std::max(std::abs(limit[i]), 1e-9));
        L.grad.push_back({});
      }
      for (int j = 0; j < 2; ++j) {
        e.at(x, moved[j].at(sigma));
        for (int i = 0; i < e.n_con; ++i) L.grad[first + i][j] = ((e.value[i] - e.limit[i]) - L.g[first + i]) / kStep;
      }
    }
  return L;
}

// The rows an LP holds: constraints using more than half their limit at every fifth checkpoint (the
// knots and an interval's middle at the usual N_ch = 10), and those that once failed. Every
// checkpoint is checked on every candidate, and a constraint that fails there joins the LP: a
// third of the rows halves the simplex's work with the same plans.
std::vector<std::size_t> rows_to_hold(const refinement::Linearisation& L, const std::set<std::size_t>& forced) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < L.g.size(); ++i)
    if ((L.g[i] / L.scale[i] > -0.5 && (L.checkpoint(i) % 5 == 0 || L.checkpoint(i) == L.n_ch)) || forced.count(i))
      rows.push_back(i);
  return rows;
}

// One iteration: linearise, solve, and take the candidate if every constraint holds at every
// checkpoint and the merit falls (t_e never above DP3's); a candidate that fails a constraint
// tightens it and the LP is solved again. True when a step was taken.
bool iterate(Search& s, refinement::Evaluator& e, const RefineOptions& o, RefineReport& rep) {
  if (!s.linearised) s.linearised = linearise(s.chain, e);
  const refinement::Linearisation& L = *s.linearised;
  const refinement::StopLinearisation stop = linearise_stop(s, e);
  refinement::StepRequest q{rows_to_hold(L, s.forced), {},    &s.forced,   s.rho, 1.0 / s.t_dp3,
                            s.variation_price,         &stop, 0.25 * s.rho};
  for (int attempt = 0; attempt < kTries; ++attempt) {
    const refinement::Step step = solve_step(s.chain, L, q, s.warm);
    if (!step.solved) return false;
    rep.lp_rows_max = std::max(rep.lp_rows_max, step.rows);
    if (step.predicted_gain < kConverged) {  // a stationary point of the linearised problem
      s.converged = true;
      return false;
    }
    Chain cand = s.chain;
    for (int k = 0; k < cand.m(); ++k) cand.d[k] += step.delta_d[k], cand.ddz[k] += step.delta_ddz[k];
    // The stop's entry moved: the stop made again from there must hold at every checkpoint.
    Segment tail = s.tail;
    if (step.delta_exit != 0 || step.delta_exit_ddz != 0) {
      if (!moved_stop(s, step.delta_exit, step.delta_exit_ddz, tail) ||
          !segment_feasible(e.p, s.tail_knot, s.tail_intervals, tail, o.check_jerk)) {
        // The linearised stop misled: a shorter move once; then the stop stays where it is (the
        // chain was converged against it before its entry was freed).
        if (attempt >= 1) {
          s.converged = true;
          return false;
        }
        q.exit_bound *= 0.25;
        continue;
      }
      cand.exit = moved_exit(s.chain, step.delta_exit, step.delta_exit_ddz);
    }
    rebuild(cand);
    const auto bad = violations(cand, e, L);
    if (bad.empty()) {
      const double tail_time = tail.duration();
      const double m = merit_of(s, cand, tail_time);
      if (!(duration(cand) + tail_time <= s.t_dp3 + s.tail_time_dp3 && m < s.merit)) return false;
      s.chain = std::move(cand);
      s.linearised.reset();
      s.tail = tail;
      s.tail_time = tail_time;
      s.merit = m;
      rep.stop_raises += step.delta_exit != 0 || step.delta_exit_ddz != 0;
      return true;
    }
    for (const auto& [row, excess] : bad) {
      s.forced.insert(row);
      q.backoff[row] += std::isfinite(excess) ? std::max(2 * excess, 1e-5) : 0.1;
      if (!std::count(q.rows.begin(), q.rows.end(), row)) q.rows.push_back(row);
    }
  }
  return false;
}

}  // namespace

SpeedProfile refine_profile(const Problem& p, const SpeedProfile& dp3, const RefineOptions& o, RefineReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  RefineReport rep;
  rep.dp3_duration_s = rep.duration_s = dp3.duration_s;
  std::size_t first = 0, last = 0;
  Search s;
  s.chain = chain_of(p, dp3, first, last, s.tail);
  const bool has_stop = last < dp3.segments.size();
  s.tail_time = has_stop ? s.tail.duration() : 0.0;
  if (has_stop && s.chain.m() >= 4) {
    s.tail_knot = s.chain.first_knot + s.chain.m();
    s.tail_intervals = static_cast<int>(std::lround(s.tail.length() / s.chain.h));
  }
  refinement::Evaluator e(p, o.check_jerk);
  // DP3's cubics as rebuilt must hold (up to rounding), and its start and stop, which stay, as DP3
  // checked them; or nothing is refined.
  bool ends_hold =
      !has_stop || s.chain.m() < 4 || segment_feasible(p, s.tail_knot, s.tail_intervals, s.tail, o.check_jerk);
  for (std::size_t k = 0; k < first && ends_hold; ++k) {
    const Segment& seg = dp3.segments[k];
    ends_hold = segment_feasible(p, static_cast<int>(std::lround(dp3.segment_start[k] / p.h())),
                                 static_cast<int>(std::lround(seg.length() / p.h())), seg, o.check_jerk);
  }
  if (s.chain.m() >= 4) s.linearised = linearise(s.chain, e);
  if (s.chain.m() >= 4 && ends_hold && violations(s.chain, e, *s.linearised).empty()) {
    s.t_dp3 = duration(s.chain);
    s.tail_time_dp3 = s.tail_time;
    // Removing all of DP3's variation may buy at most smoothness_weight of t_e; a chain without
    // any (a cruise at constant z) has none to remove, and no price.
    const double variation = ddz_variation(s.chain);
    s.variation_price = variation > 1e-12 * s.chain.zs() / s.chain.h ? o.smoothness_weight / variation : 0.0;
    rep.dp3_ddz_variation = rep.ddz_variation = ddz_variation(s.chain);
    s.merit = merit_of(s, s.chain, s.tail_time);
    // First against DP3's stop; then, from that optimum, with the stop's entry free too (a stop
    // made from a moved entry fails more often than it holds, and each failure costs an LP).
    for (const bool movable : {false, true}) {
      if (movable && !(o.move_stop && has_stop && s.tail.shape() == Segment::Shape::stop)) break;
      // A trust region shrunk to nothing by the first phase would end the second at once.
      s.movable_exit = movable, s.converged = false, s.rho = std::max(s.rho, 0.05);
      while (rep.iterations < o.max_iterations && s.rho > 1e-4 && !s.converged) {
        ++rep.iterations;
        const bool taken = iterate(s, e, o, rep);
        rep.steps_taken += taken;
        // t_e: the chain's and the stop's time and that of DP3's start, which it keeps.
        if (o.progress)
          o.progress(rep.iterations, duration(s.chain) + s.tail_time - s.t_dp3 - s.tail_time_dp3 + dp3.duration_s);
        s.rho = taken ? std::min(2 * s.rho, 0.5) : 0.5 * s.rho;
      }
    }
  }
  SpeedProfile out = dp3;
  if (rep.steps_taken) {
    // DP3's start, the chain's cubics, the stop (the rest of DP3's, or one made again).
    out.segments.assign(dp3.segments.begin(), dp3.segments.begin() + static_cast<std::ptrdiff_t>(first));
    out.segments.insert(out.segments.end(), s.chain.cubic.begin(), s.chain.cubic.end());
    if (has_stop) out.segments.push_back(s.tail);
    out.segment_start.clear();
    double at = 0;
    for (const Segment& seg : out.segments) out.segment_start.push_back(at), at += seg.length();
    for (int k = 1; k < s.chain.m(); ++k) out.z[s.chain.first_knot + k] = s.chain.knot[k].z;
    out.duration_s = 0;
    for (const Segment& seg : out.segments) out.duration_s += seg.duration();
    rep.duration_s = out.duration_s;
    rep.ddz_variation = ddz_variation(s.chain);
  }
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = rep;
  return out;
}

}  // namespace cograsp::planner
