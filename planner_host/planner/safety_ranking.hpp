// DP3's safety ranking of arrivals. Keeping one arrival per node, the fastest tends to carry the most
// acceleration (or, braking, the most deceleration) and may be unable to remove it in time: every
// node would then hold a doomed state. An arrival counts as safe when
//   (1) shedding its acceleration at a share of the path's jerk limit, reached only at the end of the
//       next interval (the segments keep z'' continuous), keeps z below the controllable envelope of
//       the second-order problem (the largest z from which rest at s = 1 is reachable), and
//   (2) from there it can still come to rest by s = 1 under the path's jerk and deceleration limits.
// The path's limits are the joints' along q' (exact for straight joint-space lines, an estimate
// elsewhere). Safety only ranks arrivals: every segment is still checked against all constraints.
#pragma once

#include <vector>

#include "planner_host/planner/problem.hpp"
#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {

// The path parameter's own limit at sample x from a joint limit (jerk or acceleration): the smallest
// limit / |q'| of the joints that move (infinite when none moves).
double path_limit(const Problem& problem, const Sample& x, double JointLimit::*limit);

// The path jerk a start or a stop takes at the rest point x: the joints' limit there, a hair inside
// so that rounding does not fail the segments made with it; as good as unlimited where jerk is not
// checked; 0 where no joint moves (no jerk phase).
double rest_path_jerk(const Problem& problem, const Sample& x, bool check_jerk);

// The shortest distance to rest from path speed v and deceleration d >= 0 under deceleration limit A
// and jerk limit J: raise the deceleration (to A at most), hold it, lower it to zero as the speed
// reaches zero. Infinite when the deceleration cannot be removed before the speed is gone.
double jerk_limited_stopping_distance(double v, double d, double A, double J);

class SafetyRanking {
 public:
  // The share of the path jerk limit the ranking assumes for shedding an acceleration: the cubics
  // follow the limit only approximately and end on discrete values, so a state that needs all of it
  // turns unsafe a few stages later; too bold a share loses the lineages riding the limit, too timid
  // a one brakes early (docs/planner.md has the measurements).
  static constexpr double kSheddingJerkShare = 0.8;

  // z_controllable: the second-order controllable envelope at every sample (empty: all are safe).
  SafetyRanking(const Problem& problem, const std::vector<double>& z_controllable);

  // Whether the state x at path position s passes (1) and (2).
  bool safe(double s, const ZState& x) const;

 private:
  struct Motion {
    double s, v, a;  // path position, speed ṡ and acceleration s̈
  };
  // (1) over the next interval: the path jerk ramps from its present value to -J; false when the
  // speed leaves the envelope on the way. Updates m to the ramp's end.
  bool shed_within_next_interval(Motion& m, double jerk_now, double J, double A) const;
  // (2) from the ramp's end: below the envelope, and rest reachable by s = 1.
  bool can_come_to_rest(const Motion& m, double J, double A) const;
  int index(double s) const;
  double envelope(double s) const;  // z_controllable, linear between samples

  const std::vector<double>& zc_;
  double h_;
  std::vector<double> jerk_, decel_;  // the path's limits at every sample
};

}  // namespace cograsp::planner
