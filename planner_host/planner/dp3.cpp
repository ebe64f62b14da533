#include "planner_host/planner/dp3.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace cograsp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  double time = kInf;
  int pred = -1;
  ZState state;  // of the incoming segment at its end
};

// Checks a segment at the checkpoints of grid interval k; false at the first violation or z <= 0.
bool segment_feasible(const Problem& p, int k, const Segment& seg, bool jerk) {
  const double h = p.h();
  for (int c = p.N_ch; c >= 1; --c) {  // the end first: most transitions fail there
    const ZState zs = seg.at(c * h / p.N_ch);
    if (!(zs.z > 0) && !(c == p.N_ch && seg.shape() == Segment::Shape::stop)) return false;
    if (!p.feasible(p.sample(k, c), zs.z, zs.dz, zs.ddz, jerk && std::isfinite(zs.ddz))) return false;
  }
  return true;
}

// A conservative window of end values: along the segment |z''| stays below the jerk limit's bound
// Z2 (for the most restrictive joint), so |z_end - z_pred| <= (|z0''| + Z2) h²/6; doubled for safety.
double window(const Problem& p, const Sample& x, const ZState& from, double h) {
  double Z2 = kInf;
  const double rz = std::sqrt(std::max(from.z, 1e-12));
  for (int j = 0; j < p.n_joints; ++j) {
    const JointCoefficients& c = x.joints[j];
    const double d = std::abs(c.dq);
    if (d < 1e-9) continue;
    Z2 = std::min(Z2, 2 * (p.limits[j].jerk / rz + std::abs(c.dddq) * from.z + 1.5 * std::abs(c.ddq * from.dz)) / d);
  }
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
  auto z_of = [&](int k, int i) { return zmax[k] * i / (Nz - 1); };
  std::vector<std::vector<Node>> nodes(Ns, std::vector<Node>(Nz));

  // Stage 1: leaving rest.
  for (int j = 1; j < Nz; ++j) {
    const Segment seg = Segment::start(z_of(1, j), h);
    if (!segment_feasible(p, 0, seg, o.check_jerk)) continue;
    nodes[1][j] = {seg.duration(), 0, seg.end()};
  }

  // Stages 2 .. N_s - 2: cubic continuations.
  long checked = 0;
  for (int k = 1; k + 1 <= Ns - 2; ++k) {
    const int threads = std::max(1, o.threads);
    std::vector<std::vector<Node>> local(threads, std::vector<Node>(Nz));
    std::vector<long> counts(threads, 0);
    auto work = [&](int t) {
      for (int i = 1 + t; i < Nz; i += threads) {
        const Node& from = nodes[k][i];
        if (!std::isfinite(from.time)) continue;
        const ZState start{z_of(k, i), from.state.dz, from.state.ddz};
        const double pred = start.z + start.dz * h + 0.5 * start.ddz * h * h;
        const double w = window(p, p.sample(k, 0), start, h);
        const double dzj = zmax[k + 1] / (Nz - 1);
        const int lo = std::max(1, static_cast<int>(std::floor((pred - w) / dzj)));
        const int hi = std::min(Nz - 1, static_cast<int>(std::ceil((pred + w) / dzj)));
        for (int j = lo; j <= hi; ++j) {
          const double zj = z_of(k + 1, j);
          const Segment seg = Segment::cubic(start, zj, h);
          ++counts[t];
          if (!segment_feasible(p, k, seg, o.check_jerk)) continue;
          const double time = from.time + seg.duration();
          Node& to = local[t][j];
          if (time < to.time) to = {time, i, seg.end()};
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
      for (int j = 1; j < Nz; ++j)
        if (local[t][j].time < nodes[k + 1][j].time) nodes[k + 1][j] = local[t][j];
    }
    for (int j = 1; j < Nz; ++j) any = any || std::isfinite(nodes[k + 1][j].time);
    if (!any) {
      const Sample& x = p.sample(k + 1, 0);
      result.infeasible = {x.s, explain_infeasible(p, x, zmax[k + 1])};
      result.transitions_checked = checked;
      return result;
    }
    if (o.progress) o.progress(k + 1, Ns - 1);
  }

  // The stop: from stage N_s - 2 to rest at s = 1.
  int best = -1;
  double best_time = kInf;
  for (int i = 1; i < Nz; ++i) {
    const Node& from = nodes[Ns - 2][i];
    if (!std::isfinite(from.time)) continue;
    Segment seg;
    if (!Segment::stop({z_of(Ns - 2, i), from.state.dz, from.state.ddz}, h, seg)) continue;
    if (!segment_feasible(p, Ns - 2, seg, o.check_jerk)) continue;
    if (from.time + seg.duration() < best_time) best_time = from.time + seg.duration(), best = i;
  }
  result.transitions_checked = checked;
  if (best < 0) {
    const Sample& x = p.sample(Ns - 1, 0);
    result.infeasible = {x.s,
                         "cannot come to rest at the end: " + explain_infeasible(p, p.sample(Ns - 2, 0), zmax[Ns - 2])};
    return result;
  }

  // Back along the predecessors, rebuilding each segment exactly as it was chosen.
  SpeedProfile prof;
  prof.duration_s = best_time;
  std::vector<int> idx(Ns, 0);
  idx[Ns - 2] = best;
  for (int k = Ns - 2; k >= 2; --k) idx[k - 1] = nodes[k][idx[k]].pred;
  prof.z.resize(Ns, 0.0);
  for (int k = 1; k <= Ns - 2; ++k) prof.z[k] = z_of(k, idx[k]);
  prof.segments.push_back(Segment::start(prof.z[1], h));
  for (int k = 1; k + 1 <= Ns - 2; ++k) {
    const Node& from = nodes[k][idx[k]];
    const ZState start{prof.z[k], from.state.dz, from.state.ddz};
    prof.segments.push_back(Segment::cubic(start, prof.z[k + 1], h));
  }
  Segment last;
  const Node& entry = nodes[Ns - 2][idx[Ns - 2]];
  Segment::stop({prof.z[Ns - 2], entry.state.dz, entry.state.ddz}, h, last);
  prof.segments.push_back(last);
  result.profile = std::move(prof);
  return result;
}

}  // namespace cograsp::planner
