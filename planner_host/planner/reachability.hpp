// The second-order time-optimal solution, without jerk limits: the lower bound DP3 is compared with.
// Reachability analysis on the samples (TOPP-RA style): with z linear between samples (z' = u
// constant), backward controllable sets [0, z_c(s_i)] from rest at s = 1, then a forward pass that
// takes the largest admissible u that stays controllable. Non-convex parts of the admissible u-set
// (the friction cone when a_μ < 0) are replaced by their hull, which keeps the result a bound.
#pragma once

#include <optional>
#include <vector>

#include "planner_host/planner/interval.hpp"
#include "planner_host/planner/problem.hpp"

namespace cograsp::planner {

struct SecondOrderResult {
  bool feasible = false;
  double duration_s = 0;
  std::vector<double> z;               // at every sample
  std::vector<double> z_controllable;  // the largest z at each sample from which rest at s = 1 is reachable
  double infeasible_s = 0;
  // Where it fails: no z at infeasible_s can still reach rest at s = 1 (the backward pass), or
  // the forward pass comes to rest there and cannot go on.
  bool cannot_come_to_rest = false;
};

SecondOrderResult solve_second_order(const Problem& problem);

// The interval of z' admissible at (sample, z) under (31), (32), (34)–(37); empty when lo > hi.
Interval admissible_dz(const Problem& problem, const Sample& x, double z);

}  // namespace cograsp::planner
