// The cruise start and stop of segment.hpp: their phases in time (jerk_phases.hpp), built from the
// ramps, holds and cruise that the shape's parameters give.
#include "planner_host/planner/segment.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::planner {

namespace {

// The ramps and the hold of a change of speed by dv (> 0) under path jerk j and at most
// acceleration a: ramps of t1 each, the acceleration held for t2 (a triangle where dv is too small
// to reach a). The distance covered from speed v0 is (v0 + dv / 2) (2 t1 + t2) by symmetry.
void trapezoid(double dv, double j, double a, double& t1, double& t2) {
  t1 = a / j;
  if (dv < a * t1) {
    t1 = std::sqrt(dv / j);
    t2 = 0;
  } else {
    t2 = dv / a - t1;
  }
}

}  // namespace

bool Segment::cruise_start(double z_end, double h, double jerk, double acceleration, Segment& out) {
  const double v = std::sqrt(z_end);
  if (!(v > 0 && jerk > 0 && acceleration > 0 && h > 0)) return false;
  double t1 = 0, t2 = 0;
  trapezoid(v, jerk, acceleration, t1, t2);
  const double opening = 0.5 * v * (2 * t1 + t2);
  if (!(opening <= h)) return false;
  Segment s;
  s.shape_ = Shape::start;
  s.cruise_ = true;
  s.h_ = h;
  s.jerk_ = jerk, s.t1_ = t1;
  s.c_ = {t2, (h - opening) / v, 0, 0};
  s.sigma1_ = opening, s.v1_ = v;  // where the cruise begins
  s.T_ = s.phases().duration();
  out = s;
  return true;
}

bool Segment::cruise_stop(const ZState& e, double h, double jerk, double acceleration, Segment& out) {
  if (!(e.z > 0 && jerk > 0 && acceleration > 0 && h > 0)) return false;
  const double v0 = std::sqrt(e.z), a0 = 0.5 * e.dz;
  const double r = a0 > 0 ? -jerk : jerk, tau0 = std::abs(a0) / jerk;  // the entry's acceleration eased off
  const double v = v0 + 0.5 * a0 * tau0;
  if (!(v > 0)) return false;
  const double ease = tau0 * (v0 + tau0 * (0.5 * a0 + tau0 * r / 6));
  double t1 = 0, t2 = 0;
  trapezoid(v, jerk, acceleration, t1, t2);
  const double braking = 0.5 * v * (2 * t1 + t2), cruise = h - ease - braking;
  if (!(cruise >= 0)) return false;
  Segment s;
  s.shape_ = Shape::stop;
  s.cruise_ = true;
  s.h_ = h;
  s.jerk_ = jerk, s.t1_ = t1;
  s.c_ = {v0, a0, r, tau0};
  s.p_ = {cruise / v, t2, acceleration};
  s.sigma1_ = ease + cruise, s.v1_ = v;
  const JerkPhases ph = s.phases();
  if (!(ph.lowest_speed() > -1e-9 * v)) return false;
  s.T_ = ph.duration();
  out = s;
  return true;
}

JerkPhases Segment::phases() const {
  if (phased_) {
    JerkPhases ph(0, 0);
    ph.add(jerk_, t1_);
    ph.add(c_[0], c_[2]);
    ph.add(c_[1], c_[3]);
    return ph;
  }
  if (shape_ == Shape::start) {
    JerkPhases ph(0, 0);
    ph.add(jerk_, t1_);
    ph.add(0, c_[0]);
    ph.add(-jerk_, t1_);
    ph.add(0, c_[1]);
    return ph;
  }
  JerkPhases ph(c_[0], c_[1]);
  ph.add(c_[2], c_[3]);
  ph.add(0, p_[0]);
  ph.add(-jerk_, t1_);
  ph.add(0, p_[1]);
  ph.add(jerk_, t1_);
  return ph;
}

ZState Segment::cruise_state(double sigma) const {
  const JerkPhases ph = phases();
  const PathMotion m = ph.at_time(ph.time_at(sigma));
  return {m.v * m.v, 2 * m.a, 2 * m.jerk / m.v};  // z'' = d(2 s̈)/ds = 2 s⃛ / ṡ
}

}  // namespace cograsp::planner
