// The refinement's ends (refine_search.hpp): the stop after the chain and the start before it,
// made again from moved states and linearised in their LP columns by forward differences.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "planner_host/planner/refine_search.hpp"
#include "planner_host/planner/safety_ranking.hpp"
#include "planner_host/planner/segment_check.hpp"

namespace cograsp::planner::refinement {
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

namespace {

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
void linearise_end_point(Evaluator& e, const Sample& x, double sigma, const Segment& end, const Segment* moved,
                         EndLinearisation& L, int jump = -1) {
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
void linearise_end_rows(Evaluator& e, int knot, int intervals, const Segment& end, const Segment* moved, double lo,
                        double hi, bool every_fifth, EndLinearisation& L) {
  const int N = e.p.N_ch;
  const double h = e.p.h();
  for (int k = 0; k < intervals; ++k)
    for (int c = 0; c <= N; ++c) {
      const double sigma = k * h + c * h / N;
      if (!(sigma > lo && sigma < hi) || (every_fifth && c % 5 != 0 && c != N)) continue;
      linearise_end_point(e, e.p.sample(knot + k, c), sigma, end, moved, L);
    }
}

// The opening accelerations (times DP3's start's) and the splits of the phases that
// phase_the_start tries.
constexpr double kOpenings[] = {0.8, 0.9, 1.0, 1.1, 1.25, 1.5, 2.0, 3.0};
constexpr double kSplits[] = {0.5, 0.25, 0.75};

}  // namespace

// The stop's time and constraints at its checkpoints (short of its rest point, which
// segment_feasible checks on every candidate) against a and b, by forward differences.
EndLinearisation linearise_stop(const Search& s, Evaluator& e) {
  EndLinearisation L;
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
EndLinearisation linearise_start(const Search& s, Evaluator& e) {
  EndLinearisation L;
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
bool phase_the_start(Search& s, Evaluator& e, bool check_jerk) {
  const Problem& p = e.p;
  if (s.head.shape() != Segment::Shape::start || s.head.cruising() || s.head.phased()) return false;
  const double J = rest_path_jerk(p, p.samples[0], check_jerk);
  const double a_ref = std::max(s.head.opening_acceleration(), 0.5 * s.chain.entry.dz);
  if (!(J > 0) || !(a_ref > 0)) return false;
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
  Linearisation L = linearise(c, e);
  if (!violations(c, e, L).empty()) return false;
  s.head = best;
  s.head_time = best.duration();
  s.chain = std::move(c);
  s.linearised = std::move(L);
  s.merit = merit_of(s, s.chain, s.tail_time, s.head_time);
  return true;
}

}  // namespace cograsp::planner::refinement
