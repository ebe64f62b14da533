#include "planner_host/planner/problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cograsp::planner {

TorqueCurve::TorqueCurve(std::vector<double> speed, std::vector<double> torque)
    : speed_(std::move(speed)), torque_(std::move(torque)) {
  if (speed_.size() != torque_.size() || (!speed_.empty() && speed_.front() != 0))
    throw std::invalid_argument("a torque curve needs as many torques as speeds, the first speed 0");
  for (std::size_t k = 1; k < speed_.size(); ++k)
    if (!(speed_[k] > speed_[k - 1])) throw std::invalid_argument("a torque curve's speeds must ascend");
  for (std::size_t k = 1; k < speed_.size(); ++k)
    slope_.push_back((torque_[k] - torque_[k - 1]) / (speed_[k] - speed_[k - 1]));
}

double TorqueCurve::at(double qd) const {
  if (speed_.empty()) return INFINITY;
  const double v = std::abs(qd);
  if (v >= speed_.back()) return torque_.back();
  std::size_t k = 1;
  while (speed_[k] < v) ++k;
  return torque_[k - 1] + slope_[k - 1] * (v - speed_[k - 1]);
}

TorqueMinorant torque_minorant(const TorqueCurve& curve, double speed) {
  if (curve.empty()) return {};
  // Through (speed, T(speed)), as steep as the lowest breakpoint before it allows: below the curve
  // at every breakpoint and so (both piecewise linear) everywhere up to `speed`.
  const double T = curve.at(speed);
  double slope = INFINITY;
  for (std::size_t k = 0; k < curve.speed().size() && curve.speed()[k] < speed; ++k)
    slope = std::min(slope, (curve.torque()[k] - T) / (speed - curve.speed()[k]));
  if (!std::isfinite(slope)) slope = 0;
  return {T + slope * speed, slope};
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::velocity:
      return "velocity";
    case Kind::acceleration:
      return "acceleration";
    case Kind::jerk:
      return "jerk";
    case Kind::torque:
      return "torque";
    case Kind::power:
      return "power";
    case Kind::normal_force:
      return "normal force";
    case Kind::friction_cone:
      return "friction cone";
  }
  return "?";
}

double Problem::z_velocity_limit(const Sample& x) const {
  double z = INFINITY;
  for (int j = 0; j < n_joints; ++j) {
    const double d = std::abs(x.joints[j].dq);
    if (d > 1e-12) z = std::min(z, (limits[j].velocity / d) * (limits[j].velocity / d));
  }
  return z;
}

namespace {

// Calls f(kind, index, value, limit) for every constraint; value and limit >= 0 except where noted.
// Returns early when f returns false.
template <class F>
bool each_constraint(const Problem& p, const Sample& x, double z, double dz, double ddz, bool jerk, F&& f) {
  const double rz = std::sqrt(std::max(z, 0.0));
  for (int j = 0; j < p.n_joints; ++j) {
    const JointCoefficients& c = x.joints[j];
    const JointLimit& l = p.limits[j];
    if (!f(Kind::velocity, j, std::abs(c.dq) * rz, l.velocity)) return false;
    if (!f(Kind::acceleration, j, std::abs(c.acceleration(z, dz)), l.acceleration)) return false;
    if (jerk && !f(Kind::jerk, j, std::abs(c.jerk_over_rz(z, dz, ddz) * rz), l.jerk)) return false;
    if (!l.torque.empty() && !f(Kind::torque, j, std::abs(c.torque(z, dz, rz)), l.torque.at(c.dq * rz))) return false;
  }
  if (p.has_power) {
    const double P = x.power(z, dz, rz);
    if (!f(Kind::power, -1, P >= 0 ? P : -P, P >= 0 ? p.power_max : -p.power_min)) return false;
  }
  for (int i = 0; i < p.n_contacts; ++i) {
    const ContactCoefficients& c = x.contacts[i];
    const double fN = c.normal(z, dz);
    // Normal force within [min, max]: as a use of the band around its centre.
    const double mid = 0.5 * (p.normal_min + p.normal_max), half = 0.5 * (p.normal_max - p.normal_min);
    if (!f(Kind::normal_force, i, std::abs(fN - mid), half)) return false;
    if (!f(Kind::friction_cone, i, c.tangential(z, dz), c.mu * std::max(fN, 0.0))) return false;
  }
  return true;
}

}  // namespace

bool Problem::feasible(const Sample& x, double z, double dz, double ddz, bool check_jerk) const {
  return each_constraint(*this, x, z, dz, ddz, check_jerk,
                         [](Kind, int, double value, double limit) { return value <= limit; });
}

Ratio Problem::worst(const Sample& x, double z, double dz, double ddz, bool with_jerk) const {
  Ratio w{-INFINITY, Kind::velocity, 0};
  each_constraint(*this, x, z, dz, ddz, with_jerk, [&](Kind k, int i, double value, double limit) {
    const double r = limit > 0 ? value / limit : (value > 0 ? INFINITY : 0.0);
    if (r > w.value) w = {r, k, i};
    return true;
  });
  return w;
}

int Problem::constraint_count(bool with_jerk) const {
  int n = 0;
  const Sample x{};
  each_constraint(*this, x, 1, 0, 0, with_jerk, [&](Kind, int, double, double) { return ++n > 0; });
  return n;
}

void Problem::constraint_values(const Sample& x, double z, double dz, double ddz, bool with_jerk, double* value,
                                double* limit, double* other_limit) const {
  int n = 0;
  each_constraint(*this, x, z, dz, ddz, with_jerk, [&](Kind k, int, double v, double l) {
    value[n] = v;
    limit[n] = l;
    // The power's two limits differ (its value is |P| against the one on P's side); every other
    // two-sided constraint has one limit for both signs.
    if (other_limit) other_limit[n] = k != Kind::power ? l : (l == power_max ? -power_min : power_max);
    ++n;
    return true;
  });
}

std::string Problem::describe(const Ratio& r) const {
  const std::string what = kind_name(r.kind);
  if (r.kind == Kind::power) return "power of both robots";
  if (r.kind == Kind::normal_force || r.kind == Kind::friction_cone)
    return what + " at the contact of " + contact_names[r.index];
  return what + " of robot '" + limits[r.index].robot + "' " + limits[r.index].joint;
}

}  // namespace cograsp::planner
