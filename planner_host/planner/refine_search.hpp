// The state of the refinement's search (refine.cpp), and its ends: the stop after the chain and
// the start before it, each made again from a moved state and linearised in the LP's columns for
// it (refine_step.hpp: EndLinearisation). Internal to the refinement; a header so that each idea
// has its file.
#pragma once

#include <cstddef>
#include <optional>
#include <set>

#include "planner_host/planner/refine_step.hpp"

namespace cograsp::planner::refinement {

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
  bool movable_entry = false;              // the LP may move the start's end (a phased start)
  double tail_time_dp3 = 0;                // DP3's stop after the chain
  double merit = 0, rho = 0.2, t_dp3 = 0;  // t_dp3: DP3's chain
  double variation_price = 0;              // the merit's weight on ddz_variation (refine_profile)
  std::set<std::size_t> forced;
  std::optional<Linearisation> linearised;  // of `chain`, until a step is taken
  WarmStart warm;
  bool converged = false;
};

// The merit of chain c after a start of head_time and before a stop of tail_time.
double merit_of(const Search& s, const Chain& c, double tail_time, double head_time);
// t_e less DP3's.
double time_gain(const Search& s);

// The chain's exit moved by a and b, and the stop made again from there (false where none exists).
ZState moved_exit(const Chain& c, double a, double b);
bool moved_stop(const Search& s, double a, double b, Segment& out);
// The stop's time and constraints against a and b.
EndLinearisation linearise_stop(const Search& s, Evaluator& e);

// The chain's entry moved by a and b, and the phased start made again to there, its opening
// acceleration scaled by 1 + cc (false where none exists).
ZState moved_entry(const Chain& c, double a, double b);
bool moved_start(const Search& s, double a, double b, double cc, Segment& out);
// The start's time, the z'' it arrives with and its constraints against a, b and c.
EndLinearisation linearise_start(const Search& s, Evaluator& e);
// DP3's start made again as a phased start to the same end, with the chain after it; false, and
// nothing changed, where none holds.
bool phase_the_start(Search& s, Evaluator& e, bool check_jerk);

}  // namespace cograsp::planner::refinement
