// One DP3 segment: z = ṡ² over [s_k, s_k + h] as a function of σ = s - s_k.
//   polynomial: z(σ) a cubic that continues z, z', z'' of the incoming segment and ends at a grid value;
//   start:      leaving rest under constant path jerk j: s = j t³/6, so z = (j t²/2)² grows like
//               σ^(4/3), which no polynomial in σ follows; then, when the jerk j is given and
//               reaches z(h) early, constant path acceleration j t₁ (z linear in σ) — the opening of
//               a double-S motion. Its duration is exact (3h/√z(h) for the jerk alone);
//   stop:       arriving at rest at s_k + h with zero acceleration, in one of two forms. Braking
//               (the end of a double-S): a cubic that continues z, z', z'' of the incoming segment,
//               then the path jerk j until rest (z = (j τ²/2)² with τ the time to go), meeting it
//               with continuous z and z'. Smooth: the distance to go is c3 τ³ + c4 τ⁴ + c5 τ⁵,
//               coefficients and duration T chosen so that z, z', z'' continue the incoming segment.
//               Both durations are exact.
//   phased start (phased()): from rest under path jerk j, then two phases of constant path jerk
//               that meet z and z' at σ = h. In time, exact (jerk_phases.hpp).
//   cruise start and cruise stop (cruising()): the same, but where the speed is reached well
//               inside the interval: from rest to the cruise at √z(h) under path jerk ±j and
//               acceleration a, then cruising to σ = h; from the entry, its acceleration eased off,
//               a cruise, then braking at a to rest at σ = h. In time, exact (jerk_phases.hpp).
#pragma once

#include <array>
#include <cmath>

#include "planner_host/planner/jerk_phases.hpp"

namespace cograsp::planner {

struct ZState {
  double z = 0, dz = 0, ddz = 0;  // z, z', z'' (derivatives in s)
};

class Segment {
 public:
  enum class Shape { polynomial, start, stop };

  // A cubic from `from` (z, z', z'') to z = z_end at σ = h.
  static Segment cubic(const ZState& from, double z_end, double h);
  // From rest at σ = 0 to z = z_end at σ = h (z_end > 0): with path jerk `jerk` for as long as
  // z_end allows and constant acceleration after it; under constant jerk alone when `jerk` cannot
  // reach z_end within h by then (or is 0).
  static Segment start(double z_end, double h, double jerk = 0);

  // From `entry` (z > 0) at σ = 0 to rest at σ = h: braking with the final path jerk `jerk` when it
  // is given (> 0), else smooth; false when no such segment matches the entry.
  static bool stop(const ZState& entry, double h, Segment& out, double jerk = 0);

  // A cruise start: from rest under the path jerk `jerk` up to the path acceleration
  // `acceleration` (less where the cruise comes first), easing it off with -jerk, then cruising at
  // √z_end to σ = h; false where the cruise is not reached within h.
  static bool cruise_start(double z_end, double h, double jerk, double acceleration, Segment& out);
  // A cruise stop: from `entry`, its acceleration eased off with the path jerk ∓`jerk`, a cruise,
  // then braking at `acceleration` with ramps of `jerk` to rest at σ = h (the path jerk may jump at
  // the entry); false where that does not fit in h.
  static bool cruise_stop(const ZState& entry, double h, double jerk, double acceleration, Segment& out);
  bool cruising() const { return cruise_; }
  // A phased start: from rest under the path jerk `jerk` up to the acceleration a0, then two
  // phases of constant path jerk, the first `split` (in (0, 1)) of their time, that meet z and z'
  // of `end` at σ = h: the acceleration falling (or rising) as a torque-limited or curved path's
  // optimum asks where it leaves rest. False where no such motion keeps its speed positive. Exact
  // in time.
  static bool phased_start(const ZState& end, double h, double jerk, double a0, double split, Segment& out);
  bool phased() const { return phased_; }
  double phase_split() const { return phased_ ? c_[2] / (c_[2] + c_[3]) : 0.0; }
  // A start's acceleration where its first jerk phase ends (0 for other shapes).
  double opening_acceleration() const { return shape_ == Shape::start ? jerk_ * t1_ : 0.0; }
  double opening_jerk() const { return shape_ == Shape::start ? jerk_ : 0.0; }  // its path jerk
  // This stop made again from another entry: the same form, final jerk and braking acceleration.
  bool stop_from(const ZState& entry, Segment& out) const;
  // Where the path jerk jumps inside the segment (the ends of a start's or a braking stop's jerk
  // phase, every phase of a cruise shape): up to 5 values of σ in (0, h), their count returned.
  int jumps(std::array<double, 5>& sigma) const;

  // The rest of a braking stop from sigma0 (before its final jerk phase) on: the same motion, with
  // its cubic taken from sigma0.
  Segment braking_tail(double sigma0) const;

  // This opening (a start to z_end with a jerk phase) with its jerk phase taken on to `boost` (> 1)
  // times its acceleration, and z quadratic after it, bending down to z_end at h (the acceleration
  // falls, as a curved or torque-limited path's optimum does where its speed grows); false where
  // that does not exist.
  bool bend(double z_end, double boost, Segment& out) const;

  ZState at(double sigma) const;
  // The path jerk at sigma (= z'' sqrt(z) / 2, finite also at a rest point, where z'' is not).
  double path_jerk(double sigma) const;
  ZState end() const { return at(h_); }
  double duration() const;               // ∫ dσ / √z over the segment
  double time_to(double sigma) const;    // ∫_0^σ dσ / √z
  double sigma_at_time(double t) const;  // inverse of time_to, t within [0, duration]
  Shape shape() const { return shape_; }
  // Where the path jerk jumps inside a start (the end of its jerk phase) or a braking stop (the
  // start of its final jerk phase); length() or 0 when it does not. A cruise start: where its
  // cruise begins; a cruise stop: where its braking begins.
  double junction() const { return sigma1_; }
  double length() const { return h_; }
  // A braking stop's final path jerk (0: the smooth form), as Segment::stop takes it.
  double final_jerk() const { return shape_ == Shape::stop ? jerk_ : 0.0; }

 private:
  static bool braking_stop(const ZState& entry, double h, double jerk, Segment& out);
  static bool smooth_stop(const ZState& entry, double h, Segment& out);
  double tau_at(double distance_to_go) const;  // stop: the time to go at that distance
  JerkPhases phases() const;                   // a cruise shape's motion in time
  ZState cruise_state(double sigma) const;
  Shape shape_ = Shape::polynomial;
  double h_ = 0;
  std::array<double, 4> c_{};            // polynomial: z = c0 + c1 σ + c2 σ² + c3 σ³
  double jerk_ = 0;                      // start: path jerk s⃛ until t1_, then constant acceleration jerk_ t1_;
                                         // braking stop: the final path jerk (0: the smooth form)
  double t1_ = 0, sigma1_ = 0, v1_ = 0;  // start: the end of its jerk phase (time, σ, ṡ); braking stop:
                                         // the final jerk phase's duration, its start σ, ṡ there
  double T_ = 0;                         // start, stop: duration
  bool bent_ = false;                    // start: z after the jerk phase is c_ in σ - σ1 (bend)
  bool cruise_ = false;                  // cruise shapes: jerk_ and t1_ their ramps, c_ and p_ the rest (phases)
  bool phased_ = false;                  // phased start: jerk_ and t1_ its ramp, c_ the phases' jerks and duration
  std::array<double, 3> p_{};            // stop: distance to go = p0 τ³ + p1 τ⁴ + p2 τ⁵
};

}  // namespace cograsp::planner
