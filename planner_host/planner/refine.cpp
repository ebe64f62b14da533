#include "planner_host/planner/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "planner_host/planner/refine_step.hpp"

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
    const bool braking = stop.shape() == Segment::Shape::stop && stop.junction() > 0;
    const int whole = braking ? std::min(static_cast<int>(std::floor(stop.junction() / c.h * (1 + 1e-12))),
                                         static_cast<int>(std::lround(stop.length() / c.h)) - 1)
                              : 0;
    // Only intervals that keep at least half their z: nearer rest a cubic's time needs the stop's
    // own integration (eight Gauss points over the whole of it are 30 % short).
    int taken = 0;
    for (; taken < whole; ++taken) {
      const ZState a = stop.at(taken * c.h), b = stop.at((taken + 1) * c.h);
      if (!(b.z >= 0.5 * a.z)) break;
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
  double merit = 0, rho = 0.2, t_dp3 = 0, variation_dp3 = 0;
  std::set<std::size_t> forced;
  refinement::WarmStart warm;
  bool converged = false;
};

double merit_of(const Search& s, const Chain& c, const RefineOptions& o) {
  return duration(c) / s.t_dp3 + o.smoothness_weight * ddz_variation(c) / s.variation_dp3;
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
  const refinement::Linearisation L = linearise(s.chain, e);
  refinement::StepRequest q{
      rows_to_hold(L, s.forced), {}, &s.forced, s.rho, 1.0 / s.t_dp3, o.smoothness_weight / s.variation_dp3};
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
    rebuild(cand);
    const auto bad = violations(cand, e, L);
    if (bad.empty()) {
      const double m = merit_of(s, cand, o);
      if (!(duration(cand) <= s.t_dp3 && m < s.merit)) return false;
      s.chain = std::move(cand);
      s.merit = m;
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
  Segment tail;
  Search s;
  s.chain = chain_of(p, dp3, first, last, tail);
  refinement::Evaluator e(p, o.check_jerk);
  // DP3's cubics as rebuilt must hold (up to rounding), or nothing is refined.
  if (s.chain.m() >= 4 && violations(s.chain, e, linearise(s.chain, e)).empty()) {
    s.t_dp3 = duration(s.chain);
    s.variation_dp3 = std::max(ddz_variation(s.chain), 1e-300);
    rep.dp3_ddz_variation = rep.ddz_variation = ddz_variation(s.chain);
    s.merit = merit_of(s, s.chain, o);
    while (rep.iterations < o.max_iterations && s.rho > 1e-4 && !s.converged) {
      ++rep.iterations;
      const bool taken = iterate(s, e, o, rep);
      rep.steps_taken += taken;
      // t_e: the chain's time and that of DP3's start and stop, which it keeps.
      if (o.progress) o.progress(rep.iterations, duration(s.chain) - s.t_dp3 + dp3.duration_s);
      s.rho = taken ? std::min(2 * s.rho, 0.5) : 0.5 * s.rho;
    }
  }
  SpeedProfile out = dp3;
  if (rep.steps_taken) {
    // DP3's start, the chain's cubics, the rest of DP3's stop.
    out.segments.assign(dp3.segments.begin(), dp3.segments.begin() + static_cast<std::ptrdiff_t>(first));
    out.segments.insert(out.segments.end(), s.chain.cubic.begin(), s.chain.cubic.end());
    if (last < dp3.segments.size()) out.segments.push_back(tail);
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
