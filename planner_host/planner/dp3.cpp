#include "planner_host/planner/dp3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <span>
#include <tuple>

#include "planner_host/planner/cubic_fan.hpp"
#include "planner_host/planner/huge_pages.hpp"
#include "planner_host/planner/parallel_for.hpp"
#include "planner_host/planner/reachability.hpp"
#include "planner_host/planner/safety_ranking.hpp"
#include "planner_host/planner/segment_check.hpp"

namespace cograsp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// No jerk-limited profile is faster than the second-order one, so z stays below its controllable
// envelope and near its optimum; the margins cover the two problems' different discretisations.
constexpr double kEnvelopeMargin = 1.02;
constexpr double kOptimumMargin = 1.05;
// The start and the stop segment each span at most this many grid intervals.
constexpr int kEndStages = 20;
// Bisections for an edge of the feasible end values (to 1/16 of a step).
constexpr int kEdgeSteps = 4;
// At most this many end values each way from the prediction (with a large jerk limit the window
// spans hundreds of buckets); the steps grow instead, and the edges are still bisected.
constexpr int kMaxSteps = 12;
// The end values tried from a node lie this fraction of the z'' range the jerk limit allows apart.
constexpr int kStepsPerJerkRange = 3;
// An arrival whose path jerk is below -this share of the path's jerk limit sheds acceleration at
// the limit (the braking class of a node).
constexpr double kBrakingJerkShare = 0.7;
// Where one interval's z'' range over the z range stays at or above this everywhere, the jerk limit
// hardly restricts an interval and the problem is second order in effect.
constexpr double kSecondOrderRestriction = 0.1;
// A stop's time bounds: the speed may exceed the velocity limit between checkpoints, and z the
// controllable envelope of the other discretisation, by this factor.
constexpr double kStopSpeedMargin = 1.05;
constexpr double kStopEnvelopeMargin = 1.05;
// Limits are used a hair inside, so that rounding does not fail the segments made with them.
constexpr double kInside = 1 - 1e-9;
// How far a bent start takes its acceleration beyond the plain opening's (Dp3::start_bent_into).
constexpr double kStartBoosts[] = {1.2, 1.5, 2.0, 2.5, 3.5, 5.0};
// The shares of the path's acceleration limit a cruise start or stop accelerates or brakes with
// (Dp3::cruise_into, Dp3::come_to_rest): where the full one fails a torque or a curved path's
// jerk terms, a smaller one may hold.
constexpr double kCruiseShares[] = {1.0, 0.7, 0.5};

enum class Outcome { outside, infeasible, feasible };  // of one end value tried

// Slots per value of z: the plain DP3's one arrival, or the braking class and two more (Dp3::slot).
int slots_per_z(const Dp3Options& o) {
  return o.arrivals_per_node <= 1 ? 1 : 3;
}

// How a node from rest left it, so that backtrack makes the same start again: the constant jerk
// alone, the double-S opening (Segment::start), the opening bent (Segment::bend), a cruise start.
enum class StartShape : std::uint8_t { constant_jerk, opening, bent, cruise };

struct Node {
  double time = kInf;
  int pred = -1;  // node index at stage pred_stage (-1: from rest)
  int pred_stage = -1;
  ZState state;       // of the incoming segment at its end
  bool safe = false;  // SafetyRanking::safe
  // From rest: the start segment's shape and its kStartBoosts or kCruiseShares entry (Dp3::start_of).
  StartShape start = StartShape::opening;
  std::uint8_t start_index = 0;

  // Safe arrivals win over unsafe ones, then the earlier one; exact ties by predecessor and z, so
  // that the winner does not depend on which thread offered it first.
  bool better_than(const Node& o) const {
    if (safe != o.safe) return safe;
    if (time != o.time) return time < o.time;
    return std::tie(pred_stage, pred, state.z) < std::tie(o.pred_stage, o.pred, o.state.z);
  }
  void keep_if_better(const Node& arrival) {
    if (arrival.better_than(*this)) *this = arrival;
  }
};

struct Stop {
  double time = kInf, jerk = 0;
  double cruise = 0;  // the braking acceleration of a cruise stop (Segment::cruise_stop; 0: none)
  int stage = -1, node = -1;
};

// A conservative window of end values: along the segment |z''| stays below the jerk limit's bound
// Z2 (of the most restrictive joint), so |z_end - z_pred| <= (|z0''| + Z2) h²/6; doubled for safety.
double window(const Problem& p, const Sample& x, const ZState& from, double h, double& Z2) {
  Z2 = kInf;
  const double rz = std::sqrt(std::max(from.z, 1e-12));
  for (int j = 0; j < p.n_joints; ++j) {
    const JointCoefficients& c = x.joints[j];
    const double d = std::abs(c.dq);
    if (d < 1e-9) continue;
    Z2 = std::min(Z2, 2 * (p.limits[j].jerk / rz + std::abs(c.dddq) * from.z + 1.5 * std::abs(c.ddq * from.dz)) / d);
  }
  return 2 * (std::abs(from.ddz) + Z2) * h * h / 6;
}

// The DP over the node grid: stage k holds N_z values of z from 0 to zmax[k], each node up to three
// arrivals (slots). Phases in order: the grid, leaving rest, the stages, coming to rest, backtracking.
class Dp3 {
 public:
  Dp3(const Problem& p, const Dp3Options& o)
      : p_(p), o_(o), Ns_(p.N_s), Nz_(o.N_z), threads_(std::max(1, o.threads)), h_(p.h()) {}
  Dp3Result solve();

 private:
  // One thread's share of a stage: its own fan and its own copy of the next stage's slots.
  // Cache-line aligned: each thread writes its own worker all the time, and two workers sharing a
  // line made a stage up to 30 % slower depending on where the vector happened to be allocated.
  struct alignas(64) StageWorker {
    CubicFan fan;
    std::vector<Node> arrivals;
    long checked = 0;
  };
  // The cubics tried from one node over one interval.
  struct Transition {
    int k, i;
    const Node& from;
    double dz_next;  // the next stage's bucket width
    StageWorker& worker;
  };

  bool build_grid(Dp3Result& result);
  void tighten_by_second_order();
  bool jerk_restricts_some_interval() const;
  int slot(int k, int j, const ZState& x) const;
  double z_of(int k, int i) const { return zmax_[k] * i / (Nz_ - 1); }

  void leave_rest();
  Infeasible infeasible_at(double s, const std::string& what, const Sample& x, double z_max) const;
  void start_into(int k, int j);
  void start_bent_into(int k, int j, const Segment& opening);
  void cruise_into(int k, int j);
  double cruise_acceleration(int share) const { return kCruiseShares[share] * path_acceleration_[0] * kInside; }
  Segment start_of(const Node& n, int k) const;
  void open_at_the_acceleration_limit(int k);
  bool started() const;

  bool advance_stage(int k, std::vector<StageWorker>& workers);
  void continue_from(const Transition& tr) const;
  Outcome try_end_value(const Transition& tr, double z_end) const;
  void bisect_edge(const Transition& tr, double ok, double bad) const;
  void search_outward(const Transition& tr, double pred, double step, int m, Outcome at_pred) const;

  Stop come_to_rest() const;
  void stop_time_bounds(int first, std::vector<double>& v_cap, std::vector<double>& rest_time) const;
  SpeedProfile backtrack(const Stop& stop) const;

  const Problem& p_;
  const Dp3Options& o_;
  const int Ns_, Nz_, threads_;
  const double h_;
  int bins_ = 1, slots_ = 0, reach_ = 1;
  bool second_order_ = false;
  double rest_jerk_ = 0;
  std::vector<double> zmax_, path_jerk_, path_acceleration_;
  SecondOrderResult envelope_;
  std::optional<SafetyRanking> safety_;
  // Every stage's slots in one block, stage by stage: on huge pages its first touch is ten faults.
  std::vector<Node, HugePageAllocator<Node>> grid_;
  std::span<Node> nodes(int k) { return {grid_.data() + stage_offset(k), static_cast<std::size_t>(slots_)}; }
  std::span<const Node> nodes(int k) const {
    return {grid_.data() + stage_offset(k), static_cast<std::size_t>(slots_)};
  }
  std::size_t stage_offset(int k) const { return static_cast<std::size_t>(k) * static_cast<std::size_t>(slots_); }
  long checked_ = 0;
};

Dp3Result Dp3::solve() {
  Dp3Result result;
  if (!build_grid(result)) return result;
  leave_rest();
  if (!started()) {
    result.infeasible = infeasible_at(0.0, "cannot leave rest: ", p_.sample(0, 0), zmax_[1]);
    return result;
  }
  std::vector<StageWorker> workers;
  for (int t = 0; t < threads_; ++t) workers.push_back({CubicFan(p_, o_.check_jerk), {}, 0});
  for (int k = 1; k + 1 <= Ns_ - 2; ++k) {
    if (!advance_stage(k, workers)) {
      const Sample& x = p_.sample(k + 1, 0);
      result.infeasible = infeasible_at(x.s, "", x, zmax_[k + 1]);
      result.transitions_checked = checked_;
      return result;
    }
    if (o_.progress) o_.progress(k + 1, Ns_ - 1);
  }
  const Stop stop = come_to_rest();
  result.transitions_checked = checked_;
  if (stop.node < 0) {
    const Sample& x = p_.sample(Ns_ - 2, 0);
    result.infeasible = infeasible_at(1.0, "cannot come to rest at the end: ", x, zmax_[Ns_ - 2]);
    return result;
  }
  result.profile = backtrack(stop);
  return result;
}

// What DP3 reports where it stops: `what` and the constraint nearest to holding at x (explain_infeasible).
Infeasible Dp3::infeasible_at(double s, const std::string& what, const Sample& x, double z_max) const {
  Infeasible r{s, what, false};
  r.reason += explain_infeasible(p_, x, z_max, &r.limits_hold_at_a_speed);
  return r;
}

// The grid: z up to the velocity-limit curve, tightened by the second-order solution; the path's own
// limits along q'; the node classes.
bool Dp3::build_grid(Dp3Result& result) {
  if (Ns_ < 4 || Nz_ < 2) {
    result.infeasible = {0, "DP3 needs N_s >= 4 and N_z >= 2"};
    return false;
  }
  zmax_.resize(Ns_);
  for (int k = 0; k < Ns_; ++k) {
    zmax_[k] = p_.z_velocity_limit(p_.sample(k, 0));
    if (!std::isfinite(zmax_[k])) {
      result.infeasible = {p_.sample(k, 0).s, "no joint moves along the path here (q' = 0)"};
      return false;
    }
  }
  envelope_ = solve_second_order(p_);
  safety_.emplace(p_, envelope_.z_controllable);
  tighten_by_second_order();
  path_jerk_.resize(Ns_);
  path_acceleration_.resize(Ns_);
  for (int k = 0; k < Ns_; ++k) {
    path_jerk_[k] = o_.check_jerk ? path_limit(p_, p_.sample(k, 0), &JointLimit::jerk) : kInf;
    path_acceleration_[k] = path_limit(p_, p_.sample(k, 0), &JointLimit::acceleration);
  }
  second_order_ = !jerk_restricts_some_interval();
  bins_ = slots_per_z(o_);
  slots_ = Nz_ * bins_;
  grid_.assign(static_cast<std::size_t>(Ns_) * slots_, Node{});
  reach_ = std::max(1, std::min(kEndStages, (Ns_ - 2) / 2));
  return true;
}

// The second-order optimum is the pointwise largest z of all profiles that meet (31), (32),
// (34)–(37); a jerk-limited profile is one of them, so it lies below: the N_z values are spent there.
void Dp3::tighten_by_second_order() {
  if (!envelope_.feasible) return;
  for (int k = 1; k + 1 < Ns_; ++k) {
    zmax_[k] = std::min(zmax_[k], kEnvelopeMargin * envelope_.z_controllable[k * p_.N_ch]);
    zmax_[k] = std::min(zmax_[k], kOptimumMargin * std::max(envelope_.z[k * p_.N_ch], 1e-9));
  }
}

// One interval's z'' range over the z range, 2 J / √z_max h² / 6 / z_max, at its smallest.
bool Dp3::jerk_restricts_some_interval() const {
  double restriction = kInf;
  for (int k = 1; k + 1 < Ns_; ++k)
    restriction =
        std::min(restriction, 2 * path_jerk_[k] / std::sqrt(std::max(zmax_[k], 1e-12)) * h_ * h_ / 6 / zmax_[k]);
  return restriction < kSecondOrderRestriction;
}

// The slot of node (k, j) an arrival goes to. A bucket's arrivals differ mostly in their jerk, and
// keeping only the earliest keeps whichever coasts at that moment: the lineage that rides the jerk
// limit into braking would be lost. So the braking ones (path jerk s⃛ = z'' √z / 2 below
// -kBrakingJerkShare J) have their own slot; where the problem is second order in effect they
// differ in z' instead, and the others split by its sign.
int Dp3::slot(int k, int j, const ZState& x) const {
  if (bins_ == 1) return j;
  const double sdddot = 0.5 * x.ddz * std::sqrt(std::max(x.z, 0.0));
  if (sdddot < -kBrakingJerkShare * path_jerk_[k]) return 3 * j;
  return 3 * j + (second_order_ && x.dz >= 0 ? 2 : 1);
}

// Leaving rest: one start segment into each of the first stages (the DP chooses its natural
// length), with the largest path jerk the joints allow at rest, then constant acceleration: the
// opening of the time-optimal double-S motion. On both threads, by end value.
void Dp3::leave_rest() {
  rest_jerk_ = rest_path_jerk(p_, p_.samples[0], o_.check_jerk);
  parallel_for(threads_, [&](int t) {
    for (int k = 1; k <= reach_; ++k)
      for (int j = 1 + t; j < Nz_; j += threads_) start_into(k, j), cruise_into(k, j);
  });
  if (rest_jerk_ > 0 && std::isfinite(path_acceleration_[0]))
    for (int k = 1; k <= reach_; ++k) open_at_the_acceleration_limit(k);
}

// The start to node (k, j): the double-S opening, or where that fails the constraints (a curved
// path adds jerk terms in ṡ), the constant jerk that just reaches the end value.
void Dp3::start_into(int k, int j) {
  for (const double jerk : {rest_jerk_, 0.0}) {
    const Segment seg = Segment::start(z_of(k, j), k * h_, jerk);
    // A jerk phase that ends before the last interval is a shorter start continued by linear z,
    // which a cubic with z'' = 0 does exactly: only those ending in their last interval are tried.
    if (jerk > 0 && seg.junction() <= (k - 1) * h_) return;
    if (!segment_feasible(p_, 0, k, seg, o_.check_jerk)) {
      if (seg.junction() < seg.length()) continue;
      return;  // it was the constant-jerk shape already: the fallback is the same segment
    }
    Node arrival{seg.duration(), -1, 0, seg.end(), safety_->safe(k * h_, seg.end())};
    arrival.start = jerk > 0 ? StartShape::opening : StartShape::constant_jerk;
    nodes(k)[slot(k, j, arrival.state)].keep_if_better(arrival);
    if (jerk > 0) start_bent_into(k, j, seg);
    return;  // the first shape that holds is the faster one
  }
}

// The same opening bent down (Segment::bend), into the same stage: with large jerk limits the
// jerk phase ends early in the first interval, and one constant acceleration over the rest of it
// must suit its most demanding checkpoint.
void Dp3::start_bent_into(int k, int j, const Segment& opening) {
  for (std::uint8_t i = 0; i < std::size(kStartBoosts); ++i) {
    Segment seg;
    if (!opening.bend(z_of(k, j), kStartBoosts[i], seg)) return;
    if (seg.junction() <= (k - 1) * h_ || !segment_feasible(p_, 0, k, seg, o_.check_jerk)) continue;
    Node arrival{seg.duration(), -1, 0, seg.end(), safety_->safe(k * h_, seg.end())};
    arrival.start = StartShape::bent, arrival.start_index = i;
    nodes(k)[slot(k, j, arrival.state)].keep_if_better(arrival);
  }
}

// The opening that reaches the end value as a cruise inside stage k's last interval
// (Segment::cruise_start): a time-optimal motion that reaches its cruise within a fraction of a
// grid interval, where a start that still accelerates at the grid point must creep up to it.
void Dp3::cruise_into(int k, int j) {
  if (!(rest_jerk_ > 0) || !std::isfinite(path_acceleration_[0])) return;
  for (std::uint8_t i = 0; i < std::size(kCruiseShares); ++i) {
    Segment seg;
    if (!Segment::cruise_start(z_of(k, j), k * h_, rest_jerk_, cruise_acceleration(i), seg)) return;
    // A cruise that begins before the last interval is a shorter one continued by a level cubic.
    if (seg.junction() <= (k - 1) * h_) continue;
    if (!segment_feasible(p_, 0, k, seg, o_.check_jerk)) continue;
    Node arrival{seg.duration(), -1, 0, seg.end(), safety_->safe(k * h_, seg.end())};
    arrival.start = StartShape::cruise, arrival.start_index = i;
    nodes(k)[slot(k, j, arrival.state)].keep_if_better(arrival);
    return;  // the fastest that holds
  }
}

// The start whose constant acceleration is exactly the path's acceleration limit: the grid's end
// values leave that acceleration up to a bucket short.
void Dp3::open_at_the_acceleration_limit(int k) {
  const double J = rest_jerk_, a1 = path_acceleration_[0] * kInside, t1 = a1 / J;
  const double v1 = 0.5 * J * t1 * t1, sigma1 = J * t1 * t1 * t1 / 6;
  const double z_end = v1 * v1 + 2 * a1 * (k * h_ - sigma1);
  if (!(sigma1 < k * h_) || !(z_end < zmax_[k])) return;
  const Segment seg = Segment::start(z_end, k * h_, J);
  if (!segment_feasible(p_, 0, k, seg, o_.check_jerk)) return;
  Node arrival{seg.duration(), -1, 0, seg.end(), safety_->safe(k * h_, seg.end())};
  const int j = std::clamp(static_cast<int>(std::lround(z_end / (zmax_[k] / (Nz_ - 1)))), 1, Nz_ - 1);
  nodes(k)[slot(k, j, arrival.state)].keep_if_better(arrival);
}

// The start segment into node n at stage k, as leave_rest made it.
Segment Dp3::start_of(const Node& n, int k) const {
  Segment seg = Segment::start(n.state.z, k * h_, n.start == StartShape::constant_jerk ? 0.0 : rest_jerk_);
  if (n.start == StartShape::bent) seg.bend(n.state.z, kStartBoosts[n.start_index], seg);
  if (n.start == StartShape::cruise)
    Segment::cruise_start(n.state.z, k * h_, rest_jerk_, cruise_acceleration(n.start_index), seg);
  return seg;
}

bool Dp3::started() const {
  for (int k = 1; k <= reach_; ++k)
    for (const Node& n : nodes(k))
      if (std::isfinite(n.time)) return true;
  return false;
}

// Stage k to k + 1: the cubic continuations of every node, each thread taking every threads-th node
// (a fixed split: which of exactly equal arrivals a thread keeps must not vary from run to run).
bool Dp3::advance_stage(int k, std::vector<StageWorker>& workers) {
  const double dz_next = zmax_[k + 1] / (Nz_ - 1);
  for (StageWorker& w : workers) w.arrivals.assign(slots_, Node{}), w.checked = 0;
  parallel_for(threads_, [&](int t) {
    for (int i = bins_ + t; i < slots_; i += threads_)
      if (std::isfinite(nodes(k)[i].time)) continue_from({k, i, nodes(k)[i], dz_next, workers[t]});
  });
  const std::span<Node> next = nodes(k + 1);
  for (const StageWorker& w : workers) {
    checked_ += w.checked;
    for (int j = bins_; j < slots_; ++j)
      if (std::isfinite(w.arrivals[j].time)) next[j].keep_if_better(w.arrivals[j]);
  }
  for (int j = bins_; j < slots_; ++j)
    if (std::isfinite(next[j].time)) return true;
  return false;
}

// The end values tried from one node. A bucket of width Δz keeps the exact state of its best
// arrival; end values as coarse as the buckets would move z'' in steps of 6 Δz / h², several times
// what the jerk limit allows, so they are spaced by a fraction of the z'' range the jerk limit
// allows, across the jerk window around the continuation's prediction. Five settling end values
// come first: C2 cubics pass a disturbance on growing (ringing), and with a large jerk limit the
// grid of end values lands on no settled state.
void Dp3::continue_from(const Transition& tr) const {
  const ZState& start = tr.from.state;
  const double h = h_, zmax = zmax_[tr.k + 1];
  const double pred = start.z + start.dz * h + 0.5 * start.ddz * h * h;
  double Z2 = 0;
  const double w = std::min(window(p_, p_.sample(tr.k, 0), start, h, Z2), zmax);
  const double step =
      std::max({std::min(Z2 * h * h / (6 * kStepsPerJerkRange), tr.dz_next), 1e-12 * zmax, w / kMaxSteps});
  const int m = std::min(static_cast<int>(std::ceil(w / step)), Nz_);
  tr.worker.fan.aim(tr.k, start, {std::max(pred - m * step, 0.0), std::min(pred + m * step, zmax)});
  // Ending with z'' = 0; ending level (z' = 0); the first step of the two-interval settle to z'' = 0
  // with z' = 0 or ±2 A (A the path's acceleration limit along q'): cruise and both limits of the
  // bang-bang motion. Its second step is the next stage's z'' = 0 end value.
  try_end_value(tr, pred - start.ddz * h * h / 6);
  try_end_value(tr, pred - (start.dz + start.ddz * h) * h / 3);
  const double A = path_acceleration_[tr.k + 1];
  for (const double target : {0.0, -2 * A, 2 * A})
    if (std::isfinite(target)) try_end_value(tr, pred + (target - start.dz - 1.5 * start.ddz * h) * h / 6);
  search_outward(tr, pred, step, m, try_end_value(tr, pred));
}

// Outward from the prediction in both directions: the feasible end values form an interval around
// it in practice, so each direction stops at its first failure after a success. A time-optimal
// profile rides its constraints and the steps are too coarse to land on one: where feasibility
// changes between two end values, the edge is bisected and offered too.
void Dp3::search_outward(const Transition& tr, double pred, double step, int m, Outcome at_pred) const {
  for (const int dir : {+1, -1}) {
    bool found = at_pred == Outcome::feasible;
    Outcome prev = at_pred;
    double z_prev = pred;
    for (int q = dir; q <= m && q >= -m; q += dir) {
      const double z_end = pred + q * step;
      const Outcome r = try_end_value(tr, z_end);
      if (r == Outcome::feasible && prev == Outcome::infeasible) bisect_edge(tr, z_end, z_prev);
      if (r == Outcome::infeasible && prev == Outcome::feasible) bisect_edge(tr, z_prev, z_end);
      if (r == Outcome::feasible) {
        found = true;
      } else if (found) {
        break;
      }
      prev = r, z_prev = z_end;
    }
  }
}

void Dp3::bisect_edge(const Transition& tr, double ok, double bad) const {
  for (int it = 0; it < kEdgeSteps; ++it) {
    const double mid = 0.5 * (ok + bad);
    (try_end_value(tr, mid) == Outcome::feasible ? ok : bad) = mid;
  }
}

// The DP3 transition: the cubic to z_end checked at the interval's checkpoints and, when feasible,
// offered to the node it falls in.
Outcome Dp3::try_end_value(const Transition& tr, double z_end) const {
  if (!(z_end > 0) || z_end > zmax_[tr.k + 1]) return Outcome::outside;
  ++tr.worker.checked;
  if (!tr.worker.fan.feasible(z_end)) return Outcome::infeasible;
  const Segment seg = Segment::cubic(tr.from.state, z_end, h_);
  Node arrival{tr.from.time + seg.duration(), tr.i, tr.k, seg.end()};
  const int j = std::clamp(static_cast<int>(std::lround(z_end / tr.dz_next)), 1, Nz_ - 1);
  Node& to = tr.worker.arrivals[slot(tr.k + 1, j, arrival.state)];
  if (to.safe && !(arrival.time < to.time)) return Outcome::feasible;  // a later one cannot beat a safe one
  arrival.safe = safety_->safe((tr.k + 1) * h_, arrival.state);
  to.keep_if_better(arrival);
  return Outcome::feasible;
}

// Coming to rest at s = 1: one stop segment from any of the last stages, matched to the state there,
// braking (the end of a double-S, with the largest path jerk the joints allow at rest) or smooth;
// the earliest that holds. Equal times by stage and node, so that the threads do not matter.
Stop Dp3::come_to_rest() const {
  const double end_jerk = rest_path_jerk(p_, p_.samples.back(), o_.check_jerk);
  const double end_acceleration = path_acceleration_[Ns_ - 1] * kInside;
  const int first = std::max(1, Ns_ - 1 - reach_);
  std::vector<double> v_cap, rest_time;
  stop_time_bounds(first, v_cap, rest_time);
  std::vector<Stop> stops(threads_);
  parallel_for(threads_, [&](int t) {
    Stop& best = stops[t];
    int n = 0;
    for (int k = first; k <= Ns_ - 2; ++k)
      for (int i = slots_ - 1; i >= bins_; --i) {
        const Node& from = nodes(k)[i];
        if (!std::isfinite(from.time) || n++ % threads_ != t) continue;
        const double L = (Ns_ - 1 - k) * h_;
        if (from.time + std::max(L / (kStopSpeedMargin * v_cap[k]), rest_time[k]) >= best.time) continue;
        for (const double jerk : {end_jerk, 0.0}) {
          Segment seg;
          if (!Segment::stop(from.state, L, seg, jerk)) continue;
          if (from.time + seg.duration() >= best.time) continue;
          if (!segment_feasible(p_, k, Ns_ - 1 - k, seg, o_.check_jerk)) continue;
          best = {from.time + seg.duration(), jerk, 0.0, k, i};
        }
        for (const double share : kCruiseShares) {
          Segment seg;
          const double a = share * end_acceleration;
          if (!(end_jerk > 0) || !Segment::cruise_stop(from.state, L, end_jerk, a, seg)) break;
          // Braking over more than the last interval is the braking stop's, whose whole intervals
          // the refinement takes into its chain (a smaller share brakes longer still).
          if (seg.junction() <= L - h_) break;
          if (from.time + seg.duration() >= best.time) continue;
          if (!segment_feasible(p_, k, Ns_ - 1 - k, seg, o_.check_jerk)) continue;
          best = {from.time + seg.duration(), end_jerk, a, k, i};
          break;
        }
      }
  });
  Stop chosen;
  for (const Stop& c : stops)
    if (c.time < chosen.time ||
        (c.time == chosen.time && std::tie(c.stage, c.node) < std::tie(chosen.stage, chosen.node)))
      chosen = c;
  return chosen;
}

// A stop over L from stage k cannot take less than L over the largest speed the velocity limit
// allows on its way, nor less than the time along the controllable envelope, above which no motion
// can still come to rest (z linear between samples: ∫ ds / √z = 2 Δs / (√z_a + √z_b) exactly).
// Nodes that cannot beat the best stop so far even so are not tried.
void Dp3::stop_time_bounds(int first, std::vector<double>& v_cap, std::vector<double>& rest_time) const {
  v_cap.assign(Ns_, 0.0);
  rest_time.assign(Ns_, 0.0);
  for (int c = static_cast<int>(p_.samples.size()) - 1, k = Ns_ - 1; k >= first; --k) {
    double z = k + 1 < Ns_ ? v_cap[k + 1] * v_cap[k + 1] : 0.0;
    for (; c >= k * p_.N_ch; --c) z = std::max(z, p_.z_velocity_limit(p_.samples[c]));
    v_cap[k] = std::sqrt(z);
  }
  if (!envelope_.feasible) return;
  const std::vector<double>& zc = envelope_.z_controllable;
  const double ds = 1.0 / (static_cast<double>(zc.size()) - 1);
  double T = 0;
  for (int c = static_cast<int>(zc.size()) - 2; c >= first * p_.N_ch; --c) {
    T += 2 * ds / (std::sqrt(kStopEnvelopeMargin * zc[c]) + std::sqrt(kStopEnvelopeMargin * zc[c + 1]));
    if (c % p_.N_ch == 0) rest_time[c / p_.N_ch] = T;
  }
}

// Back along the predecessors, rebuilding each segment exactly as it was chosen.
SpeedProfile Dp3::backtrack(const Stop& stop) const {
  SpeedProfile prof;
  prof.duration_s = stop.time;
  std::vector<std::pair<int, int>> chain;  // (stage, node) from the last before the stop back to the first
  for (int k = stop.stage, i = stop.node; k >= 1;) {
    chain.emplace_back(k, i);
    const Node& n = nodes(k)[i];
    if (n.pred < 0) break;
    i = n.pred, k = n.pred_stage;
  }
  std::reverse(chain.begin(), chain.end());
  const auto [k1, i1] = chain.front();
  const Node& first = nodes(k1)[i1];
  prof.segments.push_back(start_of(first, k1));
  prof.segment_start.push_back(0.0);
  for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
    const auto [k, i] = chain[c];
    const auto [kn, in] = chain[c + 1];
    prof.segments.push_back(Segment::cubic(nodes(k)[i].state, nodes(kn)[in].state.z, h_));
    prof.segment_start.push_back(k * h_);
  }
  Segment last;
  const ZState& entry = nodes(stop.stage)[stop.node].state;
  if (stop.cruise > 0)
    Segment::cruise_stop(entry, (Ns_ - 1 - stop.stage) * h_, stop.jerk, stop.cruise, last);
  else
    Segment::stop(entry, (Ns_ - 1 - stop.stage) * h_, last, stop.jerk);
  prof.segments.push_back(last);
  prof.segment_start.push_back(stop.stage * h_);
  prof.z.assign(Ns_, 0.0);
  for (const auto& [k, i] : chain) prof.z[k] = nodes(k)[i].state.z;
  return prof;
}

}  // namespace

std::string explain_infeasible(const Problem& p, const Sample& x, double z_max, bool* limits_hold) {
  Ratio best{kInf, Kind::velocity, 0};
  for (int i = 0; i <= 200; ++i) {
    const Ratio r = p.worst(x, z_max * i / 200, 0, 0, false);
    if (r.value < best.value) best = r;
  }
  // Above 1 the limit is broken even at the least demanding constant speed; at or below 1 every
  // limit holds at some constant speed, and what fails is the change of speed the grid allows.
  char ratio[48];
  if (best.value > 1e6)
    std::snprintf(ratio, sizeof ratio, "more than a million times its limit");
  else
    std::snprintf(ratio, sizeof ratio, "%.3g times its limit", best.value);
  if (limits_hold) *limits_hold = best.value <= 1;
  if (best.value > 1) return p.describe(best) + " (" + ratio + " even at the least demanding speed)";
  std::string m = "every limit holds at a constant speed here (the nearest, ";
  m.append(p.describe(best)).append(", at ").append(ratio);
  m.append("), but no change of speed the grid and the jerk limits allow gets through");
  return m;
}

Dp3Result solve_dp3(const Problem& problem, const Dp3Options& options) {
  return Dp3(problem, options).solve();
}

std::size_t dp3_grid_bytes(int N_s, const Dp3Options& options) {
  return static_cast<std::size_t>(N_s) * static_cast<std::size_t>(options.N_z) *
         static_cast<std::size_t>(slots_per_z(options)) * sizeof(Node);
}

}  // namespace cograsp::planner
