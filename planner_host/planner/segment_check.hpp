// A DP3 segment checked against every constraint of the problem: at the N_ch checkpoints of each grid
// interval it spans, at both sides of a jerk junction (where the path jerk jumps inside a start or a
// braking stop), and at a rest point, where z'' is infinite but the joint jerk is q' times the path
// jerk. The cubics of one interval go through CubicFan instead, which gives the same verdicts.
#pragma once

#include "planner_host/planner/problem.hpp"
#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {

// The segment starting at grid point k and spanning n grid intervals; false at the first violation
// or where z <= 0 short of a stop's end.
bool segment_feasible(const Problem& problem, int k, int n, const Segment& segment, bool check_jerk);

}  // namespace cograsp::planner
