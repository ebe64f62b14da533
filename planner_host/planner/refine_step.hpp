// One step of the refinement (refine.hpp): the cubic chain between DP3's start and stop, every
// constraint linearised around it, and the linear programme (COIN-OR CLP) whose solution is the
// step. Internal to refine.cpp; a header so that each idea has its file.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

#include "planner_host/planner/problem.hpp"
#include "planner_host/planner/segment.hpp"

namespace cograsp::planner::refinement {

// The cubics between the start and the stop: from the start's end state, each grid interval with
// its constant z''' (d) and its own z'' at its beginning, so that z'' (the path jerk) may jump at a
// knot, as a time-optimal jerk-limited motion's jerk does where it switches; z and z' continue.
// The chain ends at the state the stop continues (z'' may jump there too).
struct Chain {
  int first_knot = 0;  // grid index of the chain's first knot
  double h = 0;
  ZState entry, exit;           // fixed: the start's end, the stop's entry
  std::vector<double> d;        // m
  std::vector<double> ddz;      // m: z'' leaving each knot 0..m-1
  std::vector<ZState> knot;     // m + 1: the state leaving each knot (knot m: exit), from rebuild
  std::vector<ZState> arrival;  // m + 1: the state arriving at each knot (arrival 0: entry)
  std::vector<Segment> cubic;
  int m() const { return static_cast<int>(d.size()); }
  double zs() const;  // the largest z at a knot: the LP's scale
  double jump(int k) const { return knot[k].ddz - arrival[k].ddz; }
};

// Knots and cubics from entry, d and ddz; the last two d are solved for so that the chain arrives
// exactly at exit's z and z' (affine in them).
void rebuild(Chain& c);
double duration(const Chain& c);
double ddz_variation(const Chain& c);  // Σ |d| h + Σ |jumps|

// Every constraint at checkpoints 0..N_ch of every interval (both sides of a knot, z'' may jump
// there): value - limit, the limit it is measured against (the row's scale), the room to the other
// sign's limit, and the gradients in (z, z', z'') by forward differences.
// The other sign's room and gradient give a constraint on a signed quantity a second row where it
// once failed (its value is |u|; a step may take u through zero, where |u| is not linear).
struct Linearisation {
  int n_con = 0, n_ch = 0;
  std::vector<double> g, scale, other_room;             // value - limit, the row's scale, value + other limit
  std::vector<std::array<double, 3>> grad, grad_other;  // of value - limit, of -value - other limit
  std::size_t at(int k, int c, int i) const { return (static_cast<std::size_t>(k) * (n_ch + 1) + c) * n_con + i; }
  int interval(std::size_t row) const { return static_cast<int>(row / (static_cast<std::size_t>(n_ch + 1) * n_con)); }
  int checkpoint(std::size_t row) const { return static_cast<int>(row / n_con % (n_ch + 1)); }
};

// Evaluates every constraint of the problem at a sample (Problem::constraint_values).
struct Evaluator {
  Evaluator(const Problem& problem, bool with_jerk);
  void at(const Sample& x, const ZState& s);
  const Problem& p;
  bool jerk;
  int n_con;
  std::vector<double> value, limit, other;
};

Linearisation linearise(const Chain& c, Evaluator& e);
// A constraint exceeded by up to this much of its limit holds: rounding (DP3 rides limits exactly,
// and the chain rebuilt from its cubics differs from them in the last bits).
constexpr double kRounding = 1e-9;

// The constraints a chain violates (z <= 0 counts as the first one), as (row, excess in its scale).
std::vector<std::pair<std::size_t, double>> violations(const Chain& c, Evaluator& e, const Linearisation& L);

// The simplex basis of the last step, by row: the next LP differs little and starts from it.
struct WarmStart {
  int exit_columns = 0, entry_columns = 0;  // of the ends, after the chain's
  std::vector<unsigned char> columns;
  std::map<std::size_t, unsigned char> rows;
};

// An end of the chain that the LP may move, its columns last.
//   The stop after the chain: its entry, the chain's exit state, scaled by 1 + a (the same motion
//   there a little faster or slower) and its z'' changed by b Zs / h² besides (z'' may jump where
//   the stop begins): two columns.
//   The start before it (a phased start, Segment::phased_start): its end, the chain's entry, with
//   z and z' scaled by 1 + a and z' changed by b Zs / h besides, and the start's opening
//   acceleration scaled by 1 + c: three columns. The z'' it arrives with moves along (dddz).
// The end's duration and its constraints at the checkpoints of the grid intervals it spans,
// linearised in its columns by forward differences of the end made again from the moved state.
struct EndLinearisation {
  bool movable = false;
  int columns = 0;
  std::array<double, 3> dtime{};            // d(duration)/d(column)
  std::array<double, 3> dddz{};             // the start: d(arrival z'' h² / Zs)/d(column)
  std::vector<double> g, scale;             // value - limit, the row's scale
  std::vector<std::array<double, 3>> grad;  // d(value)/d(column)
};

struct StepRequest {
  std::vector<std::size_t> rows;                  // the constraints the LP holds
  std::map<std::size_t, double> backoff;          // tightened by this (in the row's scale): they failed before
  const std::set<std::size_t>* failed = nullptr;  // rows that once failed: held for both signs
  double rho = 0;                                 // trust region: |Δz| <= rho z at every knot
  double time_weight = 0;                         // merit = time_weight t + variation_weight ddz_variation
  double variation_weight = 0;
  const EndLinearisation* stop = nullptr;   // its columns only when movable
  double exit_bound = 0;                    // trust region: |a| <= exit_bound, |b| <= exit_bound exit z / Zs
  const EndLinearisation* start = nullptr;  // its columns only when movable
  double entry_bound = 0;  // trust region: |a|, |c| <= entry_bound, |b| <= entry_bound (z + |z'| h) / Zs
};

struct Step {
  bool solved = false;
  std::vector<double> delta_d, delta_ddz;
  double delta_exit = 0, delta_exit_ddz = 0;  // the stop's a and b (EndLinearisation)
  std::array<double, 3> delta_entry{};        // the start's a, b and c
  double predicted_gain = 0;                  // the decrease of the linearised merit
  int rows = 0;
};

Step solve_step(const Chain& c, const Linearisation& L, const StepRequest& request, WarmStart& warm);

}  // namespace cograsp::planner::refinement
