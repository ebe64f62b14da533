#include "planner_host/planner/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "planner_host/planner/refine_search.hpp"
#include "planner_host/planner/segment_check.hpp"

namespace cograsp::planner {
namespace {

using refinement::Chain;
using refinement::Search;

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
  const refinement::EndLinearisation stop = linearise_stop(s, e), start = linearise_start(s, e);
  refinement::StepRequest q{rows_to_hold(L, s.forced), {},    &s.forced,    s.rho,  1.0 / s.t_dp3,
                            s.variation_price,         &stop, 0.25 * s.rho, &start, 0.25 * s.rho};
  int stop_misses = 0, start_misses = 0;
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
        // The linearised stop misled: a shorter move once; then the stop stays where it is (each
        // miss costs an LP, and the chain was converged against it before its entry was freed).
        q.exit_bound *= ++stop_misses < 2 ? 0.25 : 0.0;
        if (stop_misses == 2) s.movable_exit = false;
        continue;
      }
      cand.exit = moved_exit(s.chain, step.delta_exit, step.delta_exit_ddz);
    }
    // The start's end moved: the start made again to there must hold at every checkpoint too.
    Segment head = s.head;
    const std::array<double, 3>& de = step.delta_entry;
    const bool entry_moved = de[0] != 0 || de[1] != 0 || de[2] != 0;
    if (entry_moved) {
      if (!moved_start(s, de[0], de[1], de[2], head) ||
          !segment_feasible(e.p, 0, s.head_intervals, head, o.check_jerk)) {
        // The same for the start.
        q.entry_bound *= ++start_misses < 2 ? 0.25 : 0.0;
        if (start_misses == 2) s.movable_entry = false;
        continue;
      }
      cand.entry = head.end();
    }
    rebuild(cand);
    const auto bad = violations(cand, e, L);
    if (bad.empty()) {
      const double tail_time = tail.duration(), head_time = head.duration();
      const double m = merit_of(s, cand, tail_time, head_time);
      if (!(duration(cand) + tail_time + head_time <= s.t_dp3 + s.tail_time_dp3 + s.head_time_dp3 && m < s.merit))
        return false;
      s.chain = std::move(cand);
      s.linearised.reset();
      s.tail = tail;
      s.tail_time = tail_time;
      s.head = head;
      s.head_time = head_time;
      s.merit = m;
      rep.stop_raises += step.delta_exit != 0 || step.delta_exit_ddz != 0;
      rep.start_moves += entry_moved;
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

// First against DP3's start and stop; then, from that optimum, with the stop's entry and the
// start's end free (an end made again from a moved state fails more often than it holds, and each
// failure costs an LP). The start moves once made again as a phased start, which may be slower
// than DP3's: the first phase's result is kept unless the second does better.
void refine_in_phases(Search& s, refinement::Evaluator& e, const RefineOptions& o, bool stop_movable,
                      bool start_movable, double dp3_duration_s, RefineReport& rep) {
  std::optional<std::pair<Search, RefineReport>> first_phase;
  for (const bool movable : {false, true}) {
    if (movable) {
      s.movable_exit = stop_movable;
      if (start_movable) {
        first_phase.emplace(s, rep);
        s.movable_entry = phase_the_start(s, e, o.check_jerk);
      }
      if (!s.movable_exit && !s.movable_entry) break;
    }
    // A trust region shrunk to nothing by the first phase would end the second at once.
    s.converged = false, s.rho = std::max(s.rho, 0.05);
    while (rep.iterations < o.max_iterations && s.rho > 1e-4 && !s.converged) {
      ++rep.iterations;
      const bool taken = iterate(s, e, o, rep);
      rep.steps_taken += taken;
      if (o.progress) o.progress(rep.iterations, dp3_duration_s + time_gain(s));
      s.rho = taken ? std::min(2 * s.rho, 0.5) : 0.5 * s.rho;
    }
  }
  // (DP3 makes no phased starts: one is the refinement's.)
  if (s.head.phased() && !(s.merit < first_phase->first.merit)) {
    const int iterations = rep.iterations;
    s = std::move(first_phase->first);
    rep = first_phase->second;
    rep.iterations = iterations;
  }
}

// The refined profile: the start (DP3's, or one made again), the chain's cubics, the stop (the
// rest of DP3's, or one made again).
SpeedProfile assemble(const SpeedProfile& dp3, const Search& s, std::size_t first, bool has_stop, RefineReport& rep) {
  SpeedProfile out = dp3;
  out.segments.assign(dp3.segments.begin(), dp3.segments.begin() + static_cast<std::ptrdiff_t>(first));
  rep.start_phased = s.head.phased();
  if (rep.start_phased) out.segments[0] = s.head;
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
  return out;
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
    if (first == 1) {
      s.head = dp3.segments[0];
      s.head_time = s.head_time_dp3 = s.head.duration();
      s.head_intervals = static_cast<int>(std::lround(s.head.length() / p.h()));
    }
    // Removing all of DP3's variation may buy at most smoothness_weight of t_e; a chain without
    // any (a cruise at constant z) has none to remove, and no price.
    const double variation = ddz_variation(s.chain);
    s.variation_price = variation > 1e-12 * s.chain.zs() / s.chain.h ? o.smoothness_weight / variation : 0.0;
    rep.dp3_ddz_variation = rep.ddz_variation = ddz_variation(s.chain);
    s.merit = merit_of(s, s.chain, s.tail_time, s.head_time);
    refine_in_phases(s, e, o, o.move_stop && has_stop && s.tail.shape() == Segment::Shape::stop,
                     o.move_start && first == 1, dp3.duration_s, rep);
  }
  SpeedProfile out = rep.steps_taken ? assemble(dp3, s, first, has_stop, rep) : dp3;
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = rep;
  return out;
}

}  // namespace cograsp::planner
