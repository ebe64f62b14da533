#include "planner_host/planner/dp3.hpp"

#include "planner_host/planner/cubic_fan.hpp"
#include "planner_host/planner/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <tuple>

namespace cograsp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEnvelopeMargin = 1.02;
constexpr double kOptimumMargin = 1.05;
constexpr int kEndStages = 20;
constexpr int kEdgeSteps = 4;  // bisections for an edge of the feasible end values (to 1/16 of a step)
// At most this many end values each way from the prediction: with a large jerk limit the window
// spans hundreds of buckets, and the steps then grow (the edges are still bisected).
constexpr int kMaxSteps = 12;
// The safety ranking assumes an acceleration is shed with this share of the path jerk limit: the
// cubics follow the jerk limit (z'' ∝ 1/√z, curved in s) only approximately and end on discrete
// values, so a state that needs the whole limit to shed in time turns unsafe a few stages later.
// Measured on the test line that just reaches its velocity limit (the other three hardly notice):
// 0.7 → +1.8 %, 0.8 → +1.0 %, 0.9 → +12 %, 1.0 → +21 % above the double-S; too bold a share loses
// the lineages that ride the limit, too timid a one brakes early.
constexpr double kSheddingJerk = 0.8;
// The share of the path jerk limit from which an arrival counts as braking (see the node classes).
constexpr double kBrakingJerk = 0.7;

enum class Outcome { outside, infeasible, feasible };  // of one end value tried

struct Node {
  double time = kInf;
  int pred = -1;  // node index at stage pred_stage (-1: from rest)
  int pred_stage = -1;
  ZState state;           // of the incoming segment at its end
  bool safe = false;      // the state can still brake below the controllable envelope (see `safe`)
  double start_jerk = 0;  // from rest: the jerk its start segment was made with (Segment::start)

  // Safe arrivals win over unsafe ones, then the earlier one; exact ties by predecessor and z, so
  // that the winner does not depend on which thread offered it first.
  bool better_than(const Node& o) const {
    if (safe != o.safe) return safe;
    if (time != o.time) return time < o.time;
    return std::tie(pred_stage, pred, state.z) < std::tie(o.pred_stage, o.pred, o.state.z);
  }
};

// The path parameter's own limit at sample x from a joint limit (jerk or acceleration): the
// smallest limit / |q'| of the joints that move (exact for straight joint-space lines, where the
// joint's value is q' times the path's; infinite when none moves).
double path_limit(const Problem& p, const Sample& x, double JointLimit::*limit) {
  double L = kInf;
  for (int j = 0; j < p.n_joints; ++j) {
    const double d = std::abs(x.joints[j].dq);
    if (d > 1e-9) L = std::min(L, p.limits[j].*limit / d);
  }
  return L;
}

// Keeping one arrival per node, the fastest one tends to carry the most acceleration (or, braking,
// the most deceleration), and so may be unable to remove it in time: every node would then hold a
// doomed state. A state counts as safe when (1) removing its acceleration at the path's jerk limit
// (a share of it, kSheddingJerk, reached only at the end of the next interval) keeps z below the
// controllable envelope of the second-order problem (the largest z from which rest at s = 1 is
// reachable), and (2) from there it can still come to rest by s = 1 under the path's jerk and
// deceleration limits (the shortest jerk-limited stopping distance fits). The path limits
// are those of the joint limits along q' (exact for straight joint-space lines, an estimate
// elsewhere); safety only ranks arrivals, every segment is still checked against all constraints.
class Safety {
 public:
  Safety(const Problem& p, const std::vector<double>& z_controllable) : zc_(z_controllable), h_(p.h()) {
    const int n = static_cast<int>(p.samples.size());
    jerk_.resize(n);
    decel_.resize(n);
    for (int i = 0; i < n; ++i) {
      jerk_[i] = path_limit(p, p.samples[i], &JointLimit::jerk);
      decel_[i] = path_limit(p, p.samples[i], &JointLimit::acceleration);
    }
  }

  bool safe(double s, const ZState& x) const {
    if (zc_.empty()) return true;
    double a = 0.5 * x.dz, v = std::sqrt(std::max(x.z, 0.0));
    const int i = index(s);
    const double J = kSheddingJerk * jerk_[i], A = decel_[i];
    // The segments keep z'' continuous, so the path jerk cannot jump to -J: over the next interval
    // (τ = h / ṡ) it goes linearly from its present value j0 to -J, and the speed may peak on the way.
    if (v > 0 && std::isfinite(x.ddz)) {
      const double j0 = 0.5 * x.ddz * v, tau = h_ / v;
      // The ramp ends early where the acceleration reaches the deceleration limit -A, which the
      // shedding then holds: a large jerk limit would take it far below -A within τ (a(t) = a + j0 t
      // - (J + j0) t² / (2 τ)), and the speed with it, and call the switch to braking unsafe an
      // interval early (2 of 50 random lines with jerk limits x1000 more than 1 % above the
      // second-order optimum; with the z' classes below, none).
      double t_end = tau;
      {
        const double c2 = -(J + j0) / (2 * tau), c1 = j0, c0 = a + A;
        if (a + j0 * tau + c2 * tau * tau < -A) {
          const double disc = c1 * c1 - 4 * c2 * c0;
          if (disc >= 0 && c2 != 0) {
            const double r = std::sqrt(disc), t1 = (-c1 + r) / (2 * c2), t2 = (-c1 - r) / (2 * c2);
            double t = tau;
            for (const double c : {t1, t2})
              if (c > 0 && c < t) t = c;
            t_end = t;
          }
        }
      }
      auto v_at = [&](double t) { return v + a * t + j0 * t * t / 2 - (J + j0) * t * t * t / (6 * tau); };
      double v_max = v;
      for (int n = 1; n <= 8; ++n) v_max = std::max(v_max, v_at(t_end * n / 8));
      const double t = t_end;
      const double s1 = s + v * t + a * t * t / 2 + j0 * t * t * t / 6 - (J + j0) * t * t * t * t / (24 * tau);
      const double v1 = v_at(t);
      a = a + j0 * t - (J + j0) * t * t / (2 * tau);
      if (!(s1 < 1) || !(v1 > 0) || v_max * v_max > envelope(s1) * (1 + 1e-9)) return false;
      s = s1, v = v1;
    }
    if (a <= 0) return v * v <= envelope(s) * (1 + 1e-9) && stopping_distance(v, -a, A, J) <= (1 - s) * (1 + 1e-6);
    const double tau = a / J;
    const double v_peak = v + a * a / (2 * J);
    const double s_peak = s + v * tau + 0.5 * a * tau * tau - J * tau * tau * tau / 6;
    return s_peak < 1 && v_peak * v_peak <= envelope(s_peak) * (1 + 1e-9) &&
           stopping_distance(v_peak, 0.0, A, J) <= (1 - s_peak) * (1 + 1e-6);
  }

  // The shortest distance to rest from speed v and deceleration d >= 0 under deceleration limit A
  // and jerk limit J: raise the deceleration (to A at most), hold it, lower it to zero as the speed
  // reaches zero. Infinite when the deceleration cannot be removed before the speed is gone.
  static double stopping_distance(double v, double d, double A, double J) {
    if (d * d / (2 * J) > v) return kInf;
    double dp = std::sqrt(J * v + 0.5 * d * d);
    double t2 = 0;
    if (dp > A) {
      dp = std::max(A, d);
      t2 = std::max(0.0, (v - (dp * dp - d * d) / (2 * J) - dp * dp / (2 * J)) / dp);
    }
    const double t1 = (dp - d) / J, t3 = dp / J;
    const double x1 = v * t1 - 0.5 * d * t1 * t1 - J * t1 * t1 * t1 / 6;
    const double v1 = v - d * t1 - 0.5 * J * t1 * t1;
    const double x2 = v1 * t2 - 0.5 * dp * t2 * t2;
    const double v2 = v1 - dp * t2;
    const double x3 = v2 * t3 - 0.5 * dp * t3 * t3 + J * t3 * t3 * t3 / 6;
    return x1 + x2 + x3;
  }

 private:
  int index(double s) const {
    return std::clamp(static_cast<int>(std::lround(s * (zc_.size() - 1))), 0, static_cast<int>(zc_.size()) - 1);
  }
  double envelope(double s) const {
    const double x = std::clamp(s, 0.0, 1.0) * (zc_.size() - 1);
    const int i = std::min(static_cast<int>(x), static_cast<int>(zc_.size()) - 2);
    const double f = x - i;
    return (1 - f) * zc_[i] + f * zc_[i + 1];
  }
  const std::vector<double>& zc_;
  double h_;
  std::vector<double> jerk_, decel_;
};

// Checks a segment that starts at grid point k and spans `n` grid intervals at all their
// checkpoints; false at the first violation or where z <= 0 short of a stop's end.
bool segment_feasible(const Problem& p, int k, int n, const Segment& seg, bool jerk) {
  const double h = p.h();
  const int last = n * p.N_ch;
  for (int c = last; c >= 1; --c) {  // the end first: most transitions fail there
    const ZState zs = seg.at(c * h / p.N_ch);
    if (!(zs.z > 0) && !(c == last && seg.shape() == Segment::Shape::stop)) return false;
    if (!p.feasible(p.samples[k * p.N_ch + c], zs.z, zs.dz, zs.ddz, jerk && std::isfinite(zs.ddz))) return false;
  }
  // Where a start's jerk phase ends or a braking stop's final one begins, the jerk (with the terms
  // in ṡ and s̈ of a curved path) is largest, and it may lie between checkpoints: check both sides
  // of it too, with the nearest checkpoint's coefficients.
  const double s1 = seg.junction();
  if (s1 > 0 && s1 < seg.length()) {
    const int c1 = std::clamp(static_cast<int>(std::lround(s1 / (h / p.N_ch))), 0, last);
    for (const double side : {s1, std::min(s1 * (1 + 1e-12) + 1e-15, seg.length())}) {
      const ZState zs = seg.at(side);
      if (!p.feasible(p.samples[k * p.N_ch + c1], zs.z, zs.dz, zs.ddz, jerk)) return false;
    }
  }
  // At a rest point z'' is infinite but the joint jerk is q' times the path jerk: check it there.
  if (jerk && seg.shape() != Segment::Shape::polynomial) {
    const bool at_end = seg.shape() == Segment::Shape::stop;
    const Sample& x = p.samples[k * p.N_ch + (at_end ? last : 0)];
    const double sj = std::abs(seg.path_jerk(at_end ? seg.length() : 0.0));
    for (int j = 0; j < p.n_joints; ++j)
      if (std::abs(x.joints[j].dq) * sj > p.limits[j].jerk) return false;
  }
  return true;
}

// A conservative window of end values: along the segment |z''| stays below the jerk limit's bound
// Z2 (for the most restrictive joint), so |z_end - z_pred| <= (|z0''| + Z2) h²/6; doubled for safety.
double window(const Problem& p, const Sample& x, const ZState& from, double h, double* z2 = nullptr) {
  double Z2 = kInf;
  const double rz = std::sqrt(std::max(from.z, 1e-12));
  for (int j = 0; j < p.n_joints; ++j) {
    const JointCoefficients& c = x.joints[j];
    const double d = std::abs(c.dq);
    if (d < 1e-9) continue;
    Z2 = std::min(Z2, 2 * (p.limits[j].jerk / rz + std::abs(c.dddq) * from.z + 1.5 * std::abs(c.ddq * from.dz)) / d);
  }
  if (z2) *z2 = Z2;
  return 2 * (std::abs(from.ddz) + Z2) * h * h / 6;
}

}  // namespace

std::string explain_infeasible(const Problem& p, const Sample& x, double z_max) {
  Ratio best{kInf, Kind::velocity, 0};
  for (int i = 0; i <= 200; ++i) {
    const Ratio r = p.worst(x, z_max * i / 200, 0, 0, false);
    if (r.value < best.value) best = r;
  }
  return p.describe(best) + " (at best " + std::to_string(best.value) + " times its limit)";
}

Dp3Result solve_dp3(const Problem& p, const Dp3Options& o) {
  Dp3Result result;
  const int Ns = p.N_s, Nz = o.N_z;
  // Slots per node: one, or the braking class and two more (see `slot`).
  const int kBins = o.arrivals_per_node <= 1 ? 1 : 3;
  const double h = p.h();
  if (Ns < 4 || Nz < 2) {
    result.infeasible = {0, "DP3 needs N_s >= 4 and N_z >= 2"};
    return result;
  }
  std::vector<double> zmax(Ns);
  for (int k = 0; k < Ns; ++k) {
    zmax[k] = p.z_velocity_limit(p.sample(k, 0));
    if (!std::isfinite(zmax[k])) {
      result.infeasible = {p.sample(k, 0).s, "no joint moves along the path here (q' = 0)"};
      return result;
    }
  }
  // No jerk-limited motion is faster than the second-order one: its controllable envelope bounds z
  // (with a margin for its different discretisation), and the N_z values span only up to it.
  const SecondOrderResult envelope = solve_second_order(p);
  const Safety safety(p, envelope.z_controllable);
  // Tighter still: the second-order optimum is the pointwise largest z of all profiles that meet
  // (31), (32), (34)–(37); a jerk-limited profile is one of them, so it lies below (a margin covers
  // the two discretisations). Spending the N_z values only there makes them finer.
  if (envelope.feasible)
    for (int k = 1; k + 1 < Ns; ++k) {
      zmax[k] = std::min(zmax[k], kEnvelopeMargin * envelope.z_controllable[k * p.N_ch]);
      zmax[k] = std::min(zmax[k], kOptimumMargin * std::max(envelope.z[k * p.N_ch], 1e-9));
    }
  auto z_of = [&](int k, int i) { return zmax[k] * i / (Nz - 1); };
  // Each node (s_k, z_j) holds two arrivals: the earliest whose path jerk s⃛ = z'' √z / 2 is at
  // least kBrakingJerk of the path's jerk limit J negative (shedding acceleration or ramping a
  // deceleration in at the limit, which is what the time-optimal motion does between its start and
  // its stop), and the earliest of the others. The arrivals that fall in one bucket differ mostly in
  // their jerk, and keeping only the earliest keeps whichever coasts at that moment: on lines that
  // accelerate straight into braking, the lineage that rode the jerk limit then lost its every safe
  // continuation within a stage or two (+5 … +11 % above the double-S on 4 of 30 random lines).
  // With the two classes all 58 measured lines are within 0.54 % (the split anywhere in
  // -0.5 … -0.8 keeps them within 1.4 %); classes by the sign of z' instead did not help them.
  std::vector<double> path_jerk(Ns), path_acceleration(Ns);
  for (int k = 0; k < Ns; ++k) {
    path_jerk[k] = o.check_jerk ? path_limit(p, p.sample(k, 0), &JointLimit::jerk) : kInf;
    path_acceleration[k] = path_limit(p, p.sample(k, 0), &JointLimit::acceleration);
  }
  // Where the jerk limit hardly restricts one interval, the problem is second order and the
  // arrivals in a bucket differ in z' instead: there the others split by the sign of z'
  // (accelerating or braking at the limit), which took the last large-jerk lines within 1 % (worst
  // of 58 +0.93 %). The measure: one interval's z'' range over the z range, 2 J / √z_max h² / 6 /
  // z_max, at its smallest along the path; 0.0002–0.0013 for the paper scenarios and lines with
  // the usual jerk limits, 0.9–1.2 with them 1000 times larger, so the split at 0.1 is far from both.
  double restriction = kInf;
  for (int k = 1; k + 1 < Ns; ++k)
    restriction = std::min(restriction, 2 * path_jerk[k] / std::sqrt(std::max(zmax[k], 1e-12)) * h * h / 6 / zmax[k]);
  const bool second_order = !(restriction < 0.1);
  auto slot = [&](int k, int j, const ZState& x) {
    if (kBins == 1) return j;
    const double sdddot = 0.5 * x.ddz * std::sqrt(std::max(x.z, 0.0));
    if (sdddot < -kBrakingJerk * path_jerk[k]) return 3 * j;
    return 3 * j + (second_order && x.dz >= 0 ? 2 : 1);
  };
  const int Nslots = Nz * kBins;
  std::vector<std::vector<Node>> nodes(Ns, std::vector<Node>(Nslots));

  // Leaving rest: one start segment into any of the first stages (its natural length is not a
  // grid interval; the DP picks the best). Tried with the largest path jerk the joints allow at
  // rest (q' s⃛ within each joint's jerk limit), which then holds a constant acceleration, the
  // opening of the time-optimal double-S motion; where that fails the constraints (a curved path
  // adds jerk terms in ṡ), under the constant jerk that just reaches the end value.
  const int reach = std::max(1, std::min(kEndStages, (Ns - 2) / 2));
  const double jerk_at_rest = o.check_jerk ? path_limit(p, p.samples[0], &JointLimit::jerk) : 1e12;
  const double rest_jerk = std::isfinite(jerk_at_rest) ? jerk_at_rest * (1 - 1e-9) : 0.0;
  // On both threads, by end value (each (k, j) has its own slots).
  auto leave_rest = [&](int t, int threads) {
    for (int k = 1; k <= reach; ++k)
      for (int j = 1 + t; j < Nz; j += threads)
        for (const double jerk : {rest_jerk, 0.0}) {
          const Segment seg = Segment::start(z_of(k, j), k * h, jerk);
          // A jerk phase that ends before the last interval is a shorter start continued by linear z
          // (which a cubic with z'' = 0 does exactly), up to where its end value falls in a bucket:
          // only starts whose jerk phase ends in their last interval are tried (20 times fewer).
          if (jerk > 0 && seg.junction() <= (k - 1) * h) break;
          if (!segment_feasible(p, 0, k, seg, o.check_jerk)) {
            if (seg.junction() < seg.length()) continue;
            break;  // it was the constant-jerk shape already: the fallback is the same segment
          }
          Node arrival{seg.duration(), -1, 0, seg.end(), safety.safe(k * h, seg.end())};
          arrival.start_jerk = jerk;
          Node& to = nodes[k][slot(k, j, arrival.state)];
          if (arrival.better_than(to)) to = arrival;
          break;  // the first shape that holds is the faster one
        }
  };
  {
    const int threads = std::max(1, o.threads);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(leave_rest, t, threads);
    leave_rest(0, threads);
    for (auto& th : pool) th.join();
  }
  // And into each of those stages the start whose constant acceleration is the path's acceleration
  // limit, the exact opening of the time-optimal motion: a grid end value leaves that acceleration
  // up to a bucket short, which with large jerk limits cost up to 0.7 % (5 of 50 random lines
  // more than 1 % above the second-order optimum without it, 2 with it).
  if (rest_jerk > 0 && std::isfinite(path_acceleration[0]))
    for (int k = 1; k <= reach; ++k) {
      const double J = rest_jerk, a1 = path_acceleration[0] * (1 - 1e-9), t1 = a1 / J;
      const double v1 = 0.5 * J * t1 * t1, sigma1 = J * t1 * t1 * t1 / 6;
      const double z_end = v1 * v1 + 2 * a1 * (k * h - sigma1);
      if (!(sigma1 < k * h) || !(z_end < zmax[k])) continue;
      const Segment seg = Segment::start(z_end, k * h, J);
      if (!segment_feasible(p, 0, k, seg, o.check_jerk)) continue;
      Node arrival{seg.duration(), -1, 0, seg.end(), safety.safe(k * h, seg.end())};
      arrival.start_jerk = J;
      const int j = std::clamp(static_cast<int>(std::lround(z_end / (zmax[k] / (Nz - 1)))), 1, Nz - 1);
      Node& to = nodes[k][slot(k, j, arrival.state)];
      if (arrival.better_than(to)) to = arrival;
    }
  bool started = false;
  for (int k = 1; k <= reach; ++k)
    for (const Node& n : nodes[k]) started = started || std::isfinite(n.time);
  if (!started) {
    result.infeasible = {0.0, "cannot leave rest: " + explain_infeasible(p, p.sample(0, 0), zmax[1])};
    return result;
  }

  // Stages 2 .. N_s - 2: cubic continuations. Each node is a bucket of width Δz around its grid
  // value that keeps the exact state (z, z', z'') of its best arrival. A grid of end values as
  // coarse as the buckets would move z'' in steps of 6 Δz / h² (several times what the jerk limit
  // allows at the paper's grid), so the end values tried from a node are spaced finer: by 1/K of the
  // z'' range that the jerk limit allows, across the jerk window around the continuation's prediction.
  // With the edges of the feasible ones bisected, a third of the range does as well as a tenth did
  // (measured on the straight lines and the paper scenarios) at half the transitions.
  constexpr int K = 3;
  long checked = 0;
  std::vector<CubicFan> fans;
  for (int t = 0; t < std::max(1, o.threads); ++t) fans.emplace_back(p, o.check_jerk);
  for (int k = 1; k + 1 <= Ns - 2; ++k) {
    const int threads = std::max(1, o.threads);
    std::vector<std::vector<Node>> local(threads, std::vector<Node>(Nslots));
    std::vector<long> counts(threads, 0);
    const double dz_next = zmax[k + 1] / (Nz - 1);
    // Each thread takes every `threads`-th node: a fixed split, so that which arrival a thread keeps
    // among exactly equal ones (the first it offers) does not vary from run to run. (Taking nodes in
    // chunks as they go waits less for the slower core of this shared machine, but then the ties
    // fall differently: a line with large jerk limits moved from +0.50 to +1.04 %.)
    auto work = [&](int t) {
      for (int i = kBins + t; i < Nslots; i += threads) {
        const Node& from = nodes[k][i];
        if (!std::isfinite(from.time)) continue;
        const ZState& start = from.state;
        const double pred = start.z + start.dz * h + 0.5 * start.ddz * h * h;
        double Z2 = 0;
        const double w = std::min(window(p, p.sample(k, 0), start, h, &Z2), zmax[k + 1]);
        const double step = std::max({std::min(Z2 * h * h / (6 * K), dz_next), 1e-12 * zmax[k + 1], w / kMaxSteps});
        const int m = std::min(static_cast<int>(std::ceil(w / step)), Nz);
        CubicFan& fan = fans[t];
        fan.aim(k, start, {std::max(pred - m * step, 0.0), std::min(pred + m * step, zmax[k + 1])});
        // One end value: checked, and when feasible offered to the node it falls in.
        auto offer = [&](double z_end) {
          if (!(z_end > 0) || z_end > zmax[k + 1]) return Outcome::outside;
          ++counts[t];
          if (!fan.feasible(z_end)) return Outcome::infeasible;
          const Segment seg = Segment::cubic(start, z_end, h);
          Node arrival{from.time + seg.duration(), i, k, seg.end()};
          const int j = std::clamp(static_cast<int>(std::lround(z_end / dz_next)), 1, Nz - 1);
          Node& to = local[t][slot(k + 1, j, arrival.state)];
          // A later arrival cannot beat a safe one, whatever its own safety.
          if (to.safe && !(arrival.time < to.time)) return Outcome::feasible;
          arrival.safe = safety.safe((k + 1) * h, arrival.state);
          if (arrival.better_than(to)) to = arrival;
          return Outcome::feasible;
        };
        // A time-optimal profile rides its constraints, and the step between end values is too
        // coarse to land on one (a third of the jerk range moves z'' by a third of its limit): where
        // feasibility changes between two end values, bisect for the edge and offer it too.
        auto edge = [&](double ok, double bad) {
          for (int it = 0; it < kEdgeSteps; ++it) {
            const double mid = 0.5 * (ok + bad);
            (offer(mid) == Outcome::feasible ? ok : bad) = mid;
          }
        };
        // Outward from the prediction in both directions; the feasible end values form an interval
        // around it in practice, so each direction stops at its first failure after a success.
        // Cubics that keep z'' continuous pass a disturbance on growing (about -3.7 times per
        // interval: ringing), and with a large jerk limit the grid of end values lands on no
        // settled state. So five end values are always tried as well: the one that ends with
        // z'' = 0, the one that ends level (z' = 0), and the first step of the two-interval settle
        // to z'' = 0 with z' = 0 or z' = ±2 A (A the path's acceleration limit along q'): cruise and
        // both limits of the time-optimal bang-bang motion. The second step is then the z'' = 0
        // end value of the next stage; the first ends at pred + (z'_T - z' - 1.5 z'' h) h / 6.
        // Without the settle to ±2 A, a line with large jerk limits that cruises at its velocity
        // limit could not switch to braking at the limit in time (11 of 30 random lines more than
        // 1 % above the second-order optimum, worst +2.0 %; with it 3 of 30, worst +1.3 %).
        offer(pred - start.ddz * h * h / 6);
        offer(pred - (start.dz + start.ddz * h) * h / 3);
        for (const double target : {0.0, -2 * path_acceleration[k + 1], 2 * path_acceleration[k + 1]})
          if (std::isfinite(target)) offer(pred + (target - start.dz - 1.5 * start.ddz * h) * h / 6);
        const Outcome at_pred = offer(pred);
        for (int dir : {+1, -1}) {
          bool found = at_pred == Outcome::feasible;
          Outcome prev = at_pred;
          double z_prev = pred;
          for (int q = dir; q <= m && q >= -m; q += dir) {
            const double z_end = pred + q * step;
            const Outcome r = offer(z_end);
            if (r == Outcome::feasible && prev == Outcome::infeasible) edge(z_end, z_prev);
            if (r == Outcome::infeasible && prev == Outcome::feasible) edge(z_prev, z_end);
            if (r == Outcome::feasible) {
              found = true;
            } else if (found) {
              break;
            }
            prev = r, z_prev = z_end;
          }
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    bool any = false;
    for (int t = 0; t < threads; ++t) {
      checked += counts[t];
      for (int j = kBins; j < Nslots; ++j)
        if (std::isfinite(local[t][j].time) && local[t][j].better_than(nodes[k + 1][j])) nodes[k + 1][j] = local[t][j];
    }
    for (int j = kBins; j < Nslots; ++j) any = any || std::isfinite(nodes[k + 1][j].time);
    if (!any) {
      const Sample& x = p.sample(k + 1, 0);
      result.infeasible = {x.s, explain_infeasible(p, x, zmax[k + 1])};
      result.transitions_checked = checked;
      return result;
    }
    if (o.progress) o.progress(k + 1, Ns - 1);
  }

  // Coming to rest at s = 1: one stop segment from any of the last stages, matched to the state
  // there. Tried braking (the end of a double-S: the largest path jerk the joints allow at rest for
  // the final phase) and smooth; the faster one that holds.
  const double jerk_at_end = o.check_jerk ? path_limit(p, p.samples.back(), &JointLimit::jerk) : 1e12;
  const double end_jerk = std::isfinite(jerk_at_end) ? jerk_at_end * (1 - 1e-9) : 0.0;
  // A stop over L cannot take less than L over the largest speed the velocity limit allows on its
  // way (5 % over it, as the limit is checked at checkpoints only), nor less than the time along the
  // controllable envelope of the second-order problem, above which no motion can still come to
  // rest (5 % over it in z, for the two discretisations; z linear between samples, where
  // ∫ ds / √z = 2 Δs / (√z_a + √z_b) exactly): nodes that cannot beat the best stop so far even so
  // are not tried.
  const int first = std::max(1, Ns - 1 - reach);
  std::vector<double> v_cap(Ns, 0.0), rest_time(Ns, 0.0);
  for (int c = static_cast<int>(p.samples.size()) - 1, k = Ns - 1; k >= first; --k) {
    double z = k + 1 < Ns ? v_cap[k + 1] * v_cap[k + 1] : 0.0;
    for (; c >= k * p.N_ch; --c) z = std::max(z, p.z_velocity_limit(p.samples[c]));
    v_cap[k] = std::sqrt(z);
  }
  if (envelope.feasible) {
    const std::vector<double>& zc = envelope.z_controllable;
    const double ds = 1.0 / (static_cast<double>(zc.size()) - 1);
    double T = 0;
    for (int c = static_cast<int>(zc.size()) - 2; c >= first * p.N_ch; --c) {
      T += 2 * ds / (std::sqrt(1.05 * zc[c]) + std::sqrt(1.05 * zc[c + 1]));
      if (c % p.N_ch == 0) rest_time[c / p.N_ch] = T;
    }
  }
  struct Stop {
    double time = kInf, jerk = 0;
    int stage = -1, node = -1;
  };
  const int threads = std::max(1, o.threads);
  std::vector<Stop> stops(threads);
  auto find_stop = [&](int t) {
    Stop& best = stops[t];
    int n = 0;
    for (int k = first; k <= Ns - 2; ++k)
      for (int i = Nslots - 1; i >= kBins; --i) {
        const Node& from = nodes[k][i];
        if (!std::isfinite(from.time) || n++ % threads != t) continue;
        const double L = (Ns - 1 - k) * h;
        if (from.time + std::max(L / (1.05 * v_cap[k]), rest_time[k]) >= best.time) continue;
        for (const double jerk : {end_jerk, 0.0}) {
          Segment seg;
          if (!Segment::stop(from.state, L, seg, jerk)) continue;
          if (from.time + seg.duration() >= best.time) continue;
          if (!segment_feasible(p, k, Ns - 1 - k, seg, o.check_jerk)) continue;
          best = {from.time + seg.duration(), jerk, k, i};
        }
      }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(find_stop, t);
    find_stop(0);
    for (auto& th : pool) th.join();
  }
  // The earliest; equal times by stage and node, so that the result does not depend on the threads.
  Stop chosen;
  for (const Stop& c : stops)
    if (c.time < chosen.time ||
        (c.time == chosen.time && std::tie(c.stage, c.node) < std::tie(chosen.stage, chosen.node)))
      chosen = c;
  const int best = chosen.node, best_stage = chosen.stage;
  const double best_time = chosen.time, best_jerk = chosen.jerk;
  result.transitions_checked = checked;
  if (best < 0) {
    const Sample& x = p.sample(Ns - 2, 0);
    result.infeasible = {1.0, "cannot come to rest at the end: " + explain_infeasible(p, x, zmax[Ns - 2])};
    return result;
  }

  // Back along the predecessors, rebuilding each segment exactly as it was chosen.
  SpeedProfile prof;
  prof.duration_s = best_time;
  std::vector<std::pair<int, int>> chain;  // (stage, node) from the last before the stop back to the first
  for (int k = best_stage, i = best; k >= 1;) {
    chain.emplace_back(k, i);
    const Node& n = nodes[k][i];
    if (n.pred < 0) break;
    i = n.pred, k = n.pred_stage;
  }
  std::reverse(chain.begin(), chain.end());
  const auto [k1, i1] = chain.front();
  prof.segments.push_back(Segment::start(nodes[k1][i1].state.z, k1 * h, nodes[k1][i1].start_jerk));
  prof.segment_start.push_back(0.0);
  for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
    const auto [k, i] = chain[c];
    const auto [kn, in] = chain[c + 1];
    prof.segments.push_back(Segment::cubic(nodes[k][i].state, nodes[kn][in].state.z, h));
    prof.segment_start.push_back(k * h);
  }
  Segment last;
  Segment::stop(nodes[best_stage][best].state, (Ns - 1 - best_stage) * h, last, best_jerk);
  prof.segments.push_back(last);
  prof.segment_start.push_back(best_stage * h);
  prof.z.assign(Ns, 0.0);
  for (const auto& [k, i] : chain) prof.z[k] = nodes[k][i].state.z;
  result.profile = std::move(prof);
  return result;
}

}  // namespace cograsp::planner
