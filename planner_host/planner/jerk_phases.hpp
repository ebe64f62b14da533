// A motion along the path under piecewise constant path jerk, in time: phases of jerk j_i for
// durations T_i from s = 0 at speed v0 and acceleration a0. The cruise shapes of segment.hpp are
// made of them: the opening of a double-S motion that levels off to a cruise inside its grid
// interval, and a cruise that brakes to rest inside its own.
#pragma once

#include <array>

namespace cograsp::planner {

struct PathMotion {
  double s = 0, v = 0, a = 0, jerk = 0;  // σ, ṡ, s̈, s⃛
};

class JerkPhases {
 public:
  static constexpr int kMax = 6;
  JerkPhases(double v0, double a0);
  // Appends a phase (durations <= 0 are left out).
  void add(double jerk, double duration);
  double duration() const { return start_[n_].t; }
  // The motion at time t in [0, duration()] (the jerk of the phase that begins there).
  PathMotion at_time(double t) const;
  // The time at which σ is reached, for σ in [0, length()]: the speed must be positive inside.
  double time_at(double sigma) const;
  // The smallest speed over the phases (at their ends or where the acceleration crosses zero).
  double lowest_speed() const;
  int phases() const { return n_; }
  double phase_start_s(int i) const { return start_[i].s; }

 private:
  struct Knot {
    double t = 0, s = 0, v = 0, a = 0;
  };
  static PathMotion motion(const Knot& k) { return {k.s, k.v, k.a, 0}; }
  PathMotion within(int i, double tau) const;
  int n_ = 0;
  std::array<double, kMax> jerk_{}, duration_{};
  std::array<Knot, kMax + 1> start_{};
};

}  // namespace cograsp::planner
