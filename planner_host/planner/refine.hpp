// The refinement after DP3: the cubics of a DP3 profile between its start and its stop (which stay
// as they are) are taken to a smooth local optimum of the same problem by sequential linear
// programming. The unknowns are the third derivatives z''' of the cubics (one per grid interval);
// z, z', z'' at every checkpoint are affine in them. Each step linearises every constraint of
// problem.hpp around the current profile, bounds the change of z at the grid points (a trust
// region), and minimises the linearised t_e plus a small price on the total variation of z''. A
// step is taken only when the same constraint code holds at every checkpoint and t_e does not grow,
// so every iterate is feasible and the result is never slower than DP3's.
#pragma once

#include <functional>

#include "planner_host/planner/dp3.hpp"
#include "planner_host/planner/problem.hpp"

namespace cograsp::planner {

struct RefineOptions {
  bool check_jerk = true;
  int max_iterations = 60;
  // What removing all of DP3's variation of z'' may cost, as a fraction of t_e: a tie-breaker
  // between equally fast profiles, never a reason to be slower than DP3.
  double smoothness_weight = 1e-3;
  // Once the chain converged against DP3's stop, refine on with the stop's entry free (the stop
  // made again from wherever the chain ends).
  bool move_stop = true;
  // With it, refine on with the start's end free too: DP3's start made again as a phased start
  // (Segment::phased_start) that reaches wherever the chain begins.
  bool move_start = true;
  // Called after every iteration with its number and the t_e then; may throw to stop the
  // refinement (the plan's --time-limit does).
  std::function<void(int iteration, double duration_s)> progress;
};

struct RefineReport {
  int iterations = 0, steps_taken = 0, lp_rows_max = 0;
  int stop_raises = 0;        // steps that moved the stop's entry (refine_step.hpp: EndLinearisation)
  int start_moves = 0;        // steps that moved the start's end
  bool start_phased = false;  // DP3's start was made again as a phased start (RefineOptions::move_start)
  double dp3_duration_s = 0, duration_s = 0;
  double dp3_ddz_variation = 0, ddz_variation = 0;  // total variation of z'' over the refined cubics
  double time_s = 0;
};

// The refined profile (the DP3 profile itself when it has fewer than four cubics to work on).
SpeedProfile refine_profile(const Problem& problem, const SpeedProfile& dp3, const RefineOptions& options,
                            RefineReport* report = nullptr);

}  // namespace cograsp::planner
