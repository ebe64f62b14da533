// DP3: time-optimal path following with jerk limits by dynamic programming (section V.C, after
// Kaserer, Gattringer, Müller 2019). Grid s_0..s_{N_s-1}, N_z values of z = ṡ² per grid point from 0
// up to the velocity-limit curve. A transition from (s_k, z_i) to (s_{k+1}, z_j) is the segment that
// continues an incoming segment kept at (s_k, z_i) with continuous z, z', z'' and ends at z_j; every
// constraint is checked at the N_ch checkpoints inside it (cubic_fan.hpp), its time is ∫ ds/√z. A
// node keeps its best arrival of each of two classes (shedding acceleration at the jerk limit or
// not; the latter split by the sign of z' where the jerk limit hardly matters: `arrivals_per_node`),
// the plain DP3 one arrival. The first segment
// leaves rest and the last arrives at rest under bounded path jerk (segment.hpp); each may span
// several grid intervals, so that the DP can choose their natural lengths.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner_host/planner/problem.hpp"
#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {

struct Dp3Options {
  int N_z = 1020;
  int threads = 2;
  bool check_jerk = true;
  // 1: the earliest arrival per node, the plain DP3; 2: also the earliest of those that shed
  // acceleration at the jerk limit, and where the jerk limit hardly restricts an interval the
  // others apart by the sign of z' (see dp3.cpp for why).
  int arrivals_per_node = 2;
  std::function<void(int stage, int stages)> progress;  // called after every stage
};

struct SpeedProfile {
  std::vector<Segment> segments;      // in order: a start, cubics of one grid interval each, a stop
  std::vector<double> segment_start;  // s where each segment begins
  std::vector<double> z;              // at the grid points (0 inside the start and stop segments)
  double duration_s = 0;
};

struct Infeasible {
  double s = 0;
  std::string reason;  // the constraint that leaves no feasible z
  // Every limit holds at some constant speed there: what fails is a change of speed, so the grid
  // or the jerk limits may be what stops DP3 (make_plan asks the second-order problem).
  bool limits_hold_at_a_speed = false;
};

struct Dp3Result {
  std::optional<SpeedProfile> profile;
  Infeasible infeasible;  // when there is no profile
  long transitions_checked = 0;
};

Dp3Result solve_dp3(const Problem& problem, const Dp3Options& options);

// The memory DP3's node grid takes for N_s grid points of options.N_z values of z (all arrivals of
// every node).
std::size_t dp3_grid_bytes(int N_s, const Dp3Options& options);

// The constraint that the most favourable z violates least at sample `x` (z' = z'' = 0): what to
// say when no z is feasible there; `limits_hold` (if given) says whether every limit holds at some
// constant speed.
std::string explain_infeasible(const Problem& problem, const Sample& x, double z_max, bool* limits_hold = nullptr);

}  // namespace cograsp::planner
