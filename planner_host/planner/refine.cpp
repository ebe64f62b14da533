#include "planner_host/planner/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "planner_host/planner/refine_step.hpp"
#include "planner_host/planner/safety_ranking.hpp"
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
  Segment tail;                             // the rest of the stop after the chain
  double tail_time = 0;                     // its duration
  int tail_knot = 0, tail_intervals = 0;    // where it begins, the grid intervals it spans
  bool movable_exit = false;                // the LP may move the stop's entry (EndLinearisation)
  Segment head;                             // the start before the chain (first == 1)
  double head_time = 0, head_time_dp3 = 0;  // its duration, and DP3's start's
  int head_intervals = 0;
  bool movable_entry = false;              // the LP may move the start's end: a phased start (EndLinearisation)
  bool phased_head = false;                // head is DP3's start made again as a phased start
  double tail_time_dp3 = 0;                // DP3's stop after the chain
  double merit = 0, rho = 0.2, t_dp3 = 0;  // t_dp3: DP3's chain
  double variation_price = 0;              // the merit's weight on ddz_variation (refine_profile)
  std::set<std::size_t> forced;
  std::optional<refinement::Linearisation> linearised;  // of `chain`, until a step is taken
  refinement::WarmStart warm;
  bool converged = false;
};

// The merit of chain c after a start of head_time and before a stop of tail_time.
double merit_of(const Search& s, const Chain& c, double tail_time, double head_time) {
  return (duration(c) + tail_time - s.tail_time_dp3 + head_time - s.head_time_dp3) / s.t_dp3 +
         s.variation_price * ddz_variation(c);
}

// t_e less DP3's.
double time_gain(const Search& s) {
  return duration(s.chain) + s.tail_time - s.t_dp3 - s.tail_time_dp3 + s.head_time - s.head_time_dp3;
}

// The chain's exit moved by a and b (EndLinearisation).
ZState moved_exit(const Chain& c, double a, double b) {
  const ZState& x = c.exit;
  return {x.z * (1 + a), x.dz * (1 + a), x.ddz * (1 + a) + b * c.zs() / (c.h * c.h)};
}

// The stop made again from the moved exit; false where no such stop exists.
bool moved_stop(const Search& s, double a, double b, Segment& out) {
  return s.tail.stop_from(moved_exit(s.chain, a, b), out);
}

// The step in an end's columns of the forward differences.
constexpr double kStep = 1e-6;

// Just past jump i of a segment's path jerk.
double past_jump(const Segment& seg, int jump) {
  std::array<double, 5> sigma{};
  seg.jumps(sigma);
  return sigma[static_cast<std::size_t>(jump)] * (1 + 1e-12) + 1e-15;
}
// One point of an end: its constraints with the coefficients of sample x at σ, or, with jump >= 0,
// just past that jump of each segment (which moves with it), and their gradients in its columns:
// moved[j] is the end made again a step kStep along column j.
void linearise_end_point(refinement::Evaluator& e, const Sample& x, double sigma, const Segment& end,
                         const Segment* moved, refinement::EndLinearisation& L, int jump = -1) {
  e.at(x, end.at(jump < 0 ? sigma : past_jump(end, jump)));
  const std::vector<double> value = e.value, limit = e.limit;
  const std::size_t first = L.g.size();
  for (int i = 0; i < e.n_con; ++i) {
    L.g.push_back(value[i] - limit[i]);
    L.scale.push_back(std::max(std::abs(limit[i]), 1e-9));
    L.grad.push_back({});
  }
  for (int j = 0; j < L.columns; ++j) {
    e.at(x, moved[j].at(jump < 0 ? sigma : past_jump(moved[j], jump)));
    for (int i = 0; i < e.n_con; ++i) L.grad[first + i][j] = ((e.value[i] - e.limit[i]) - L.g[first + i]) / kStep;
  }
}

// The same at the checkpoints of its grid intervals from `knot` on, those with σ in (lo, hi) and,
// with every_fifth, only every fifth (as rows_to_hold takes the chain's: segment_feasible checks
// them all).
void linearise_end_rows(refinement::Evaluator& e, int knot, int intervals, const Segment& end, const Segment* moved,
                        double lo, double hi, bool every_fifth, refinement::EndLinearisation& L) {
  const int N = e.p.N_ch;
  const double h = e.p.h();
  for (int k = 0; k < intervals; ++k)
    for (int c = 0; c <= N; ++c) {
      const double sigma = k * h + c * h / N;
      if (!(sigma > lo && sigma < hi) || (every_fifth && c % 5 != 0 && c != N)) continue;
      linearise_end_point(e, e.p.sample(knot + k, c), sigma, end, moved, L);
    }
}

// The stop's time and constraints at its checkpoints (short of its rest point, which
// segment_feasible checks on every candidate) against a and b, by forward differences.
refinement::EndLinearisation linearise_stop(const Search& s, refinement::Evaluator& e) {
  refinement::EndLinearisation L;
  Segment moved[2];
  if (!s.movable_exit || !moved_stop(s, kStep, 0, moved[0]) || !moved_stop(s, 0, kStep, moved[1])) return L;
  L.movable = true;
  L.columns = 2;
  for (int j = 0; j < 2; ++j) L.dtime[j] = (moved[j].duration() - s.tail_time) / kStep;
  const double h = s.chain.h;
  linearise_end_rows(e, s.tail_knot, s.tail_intervals, s.tail, moved, -1.0, s.tail.length() - 1e-9 * h, true, L);
  return L;
}

// The chain's entry moved by a and b, as the start made again from there ends (EndLinearisation).
ZState moved_entry(const Chain& c, double a, double b) {
  const ZState& x = c.entry;
  return {x.z * (1 + a), x.dz * (1 + a) + b * c.zs() / c.h, 0};
}

// The phased start made again to the moved entry, its opening acceleration scaled by 1 + cc.
bool moved_start(const Search& s, double a, double b, double cc, Segment& out) {
  return Segment::phased_start(moved_entry(s.chain, a, b), s.head.length(), s.head.opening_jerk(),
                               s.head.opening_acceleration() * (1 + cc), s.head.phase_split(), out);
}

// The start's time, the z'' it arrives with and its constraints at every checkpoint but its rest
// point, against a, b and c, by forward differences.
refinement::EndLinearisation linearise_start(const Search& s, refinement::Evaluator& e) {
  refinement::EndLinearisation L;
  Segment moved[3];
  if (!s.movable_entry || !moved_start(s, kStep, 0, 0, moved[0]) || !moved_start(s, 0, kStep, 0, moved[1]) ||
      !moved_start(s, 0, 0, kStep, moved[2]))
    return L;
  L.movable = true;
  L.columns = 3;
  const double h = s.chain.h, ddz_scale = h * h / s.chain.zs();
  for (int j = 0; j < 3; ++j) {
    L.dtime[j] = (moved[j].duration() - s.head_time) / kStep;
    L.dddz[j] = (moved[j].end().ddz - s.head.end().ddz) * ddz_scale / kStep;
  }
  linearise_end_rows(e, 0, s.head_intervals, s.head, moved, 1e-9 * h, INFINITY, false, L);
  // Where its path jerk jumps (an extreme of the acceleration, which segment_feasible checks on
  // both sides with the nearest checkpoint's coefficients): the far side.
  std::array<double, 5> jumps{}, moved_jumps{};
  const int n = s.head.jumps(jumps);
  for (const Segment& m : moved)
    if (m.jumps(moved_jumps) != n) return L;  // each jump must have its counterpart
  const double checkpoint = h / e.p.N_ch;
  for (int i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(std::lround(jumps[static_cast<std::size_t>(i)] / checkpoint));
    linearise_end_point(e, e.p.samples[c], 0, s.head, moved, L, i);
  }
  return L;
}

// DP3's start made again as a phased start to the same end, the fastest that holds of a few
// opening accelerations and splits of its phases, with the chain after it (whose z'' may now jump
// at its first knot); false, and nothing changed, where none holds. It may be slower than DP3's:
// refine_profile keeps the first phase's result where the second does not gain that back.
constexpr double kOpenings[] = {0.8, 0.9, 1.0, 1.1, 1.25, 1.5, 2.0, 3.0};
constexpr double kSplits[] = {0.5, 0.25, 0.75};
bool phase_the_start(Search& s, refinement::Evaluator& e, bool check_jerk) {
  const Problem& p = e.p;
  if (s.head.shape() != Segment::Shape::start || s.head.cruising() || s.head.phased()) return false;
  const double J = check_jerk ? path_limit(p, p.samples[0], &JointLimit::jerk) * (1 - 1e-9) : 1e12;
  const double a_ref = std::max(s.head.opening_acceleration(), 0.5 * s.chain.entry.dz);
  if (!std::isfinite(J) || !(J > 0) || !(a_ref > 0)) return false;
  Segment best;
  bool found = false;
  for (const double split : kSplits)
    for (const double f : kOpenings) {
      Segment seg;
      if (!Segment::phased_start(s.chain.entry, s.head.length(), J, f * a_ref, split, seg)) continue;
      if (found && !(seg.duration() < best.duration())) continue;
      if (!segment_feasible(p, 0, s.head_intervals, seg, check_jerk)) continue;
      best = seg, found = true;
    }
  if (!found) return false;
  Chain c = s.chain;
  c.entry = best.end();
  rebuild(c);
  refinement::Linearisation L = linearise(c, e);
  if (!violations(c, e, L).empty()) return false;
  s.head = best;
  s.head_time = best.duration();
  s.chain = std::move(c);
  s.linearised = std::move(L);
  s.merit = merit_of(s, s.chain, s.tail_time, s.head_time);
  return true;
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
        s.movable_entry = s.phased_head = phase_the_start(s, e, o.check_jerk);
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
  if (s.phased_head && !(s.merit < first_phase->first.merit)) {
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
  if (s.phased_head) out.segments[0] = s.head;
  rep.start_phased = s.phased_head;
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
