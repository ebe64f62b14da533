#include "planner_host/path/object_path.hpp"

#include <cmath>

#include "planner_host/io/input_error.hpp"

namespace cograsp::path {
namespace {

using math::Mat3;
using math::Vec3;

std::vector<double> chord_knots(const scenario::PathSpec& spec, const std::vector<Vec3>& phi) {
  std::vector<double> knots{0.0};
  for (std::size_t k = 1; k < spec.waypoints.size(); ++k) {
    const Vec3 dp = spec.waypoints[k].position_m - spec.waypoints[k - 1].position_m;
    const Vec3 dphi = phi[k] - phi[k - 1];
    knots.push_back(knots.back() + std::sqrt(num::dot(dp, dp)) +
                    spec.rotation_length_m_per_rad * std::sqrt(num::dot(dphi, dphi)));
  }
  return knots;
}

std::vector<Vec3> rotation_vectors(const scenario::PathSpec& spec, const std::string& file) {
  std::vector<Vec3> phi;
  const Mat3& R0 = spec.waypoints.front().rotation;
  for (std::size_t k = 0; k < spec.waypoints.size(); ++k) {
    const Vec3 v = math::log_so3(num::transpose_mul<double>(R0, spec.waypoints[k].rotation));
    if (std::sqrt(num::dot(v, v)) > M_PI - 1e-3)
      throw io::input_error(file, 0, "path.waypoints[" + std::to_string(k) + "]",
                            "turns by 180 degrees or more from the first waypoint; add intermediate waypoints");
    phi.push_back(v);
  }
  return phi;
}

std::vector<Vec3> positions(const scenario::PathSpec& spec) {
  std::vector<Vec3> p;
  for (const auto& w : spec.waypoints) p.push_back(w.position_m);
  return p;
}

std::vector<double> normalised(std::vector<double> knots, const std::string& file) {
  if (!(knots.back() > 0)) throw io::input_error(file, 0, "path.waypoints", "all waypoints are the same pose");
  for (std::size_t k = 1; k < knots.size(); ++k)
    if (!(knots[k] > knots[k - 1]))
      throw io::input_error(file, 0, "path.waypoints[" + std::to_string(k) + "]", "repeats the previous waypoint");
  const double L = knots.back();
  for (double& k : knots) k /= L;
  return knots;
}

}  // namespace

ObjectPath::ObjectPath(const scenario::PathSpec& spec, const std::string& file)
    : R0_(spec.waypoints.front().rotation),
      position_(normalised(chord_knots(spec, rotation_vectors(spec, file)), file), positions(spec)),
      rotation_(position_.knots(), rotation_vectors(spec, file)) {
  // Length and largest rotation by fine sampling (for reports, not for planning).
  Vec3 prev{};
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const auto k = kinematics(static_cast<double>(i) / n);
    if (i > 0) {
      const Vec3 d = k.r - prev;
      length_m_ += std::sqrt(num::dot(d, d));
    }
    prev = k.r;
    rotation_rad_ = std::max(rotation_rad_, math::rotation_angle_between(R0_, k.R));
  }
}

PoseExpansion<ObjectPath::kOrder> ObjectPath::expand(double s) const {
  using J = math::Jet<kOrder>;
  PoseExpansion<kOrder> e;
  e.position = position_.expand<kOrder>(s);
  const num::Mat3<J> E = math::exp_so3(rotation_.expand<kOrder>(s));
  num::Mat3<J> R0{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R0.m[i][j] = J::constant(R0_.m[i][j]);
  e.rotation = num::mul<J>(R0, E);
  return e;
}

ObjectKinematics ObjectPath::kinematics(double s) const {
  using J3 = math::Jet<kOrder - 1>;
  const PoseExpansion<kOrder> e = expand(s);
  ObjectKinematics k;
  for (int d = 0; d < 3; ++d) {
    k.r[d] = e.position[d].derivative(0);
    k.dr[d] = e.position[d].derivative(1);
    k.ddr[d] = e.position[d].derivative(2);
    k.dddr[d] = e.position[d].derivative(3);
  }
  // [ω(s)]x = R'(s) R(s)^T, as a series one order lower.
  num::Mat3<J3> dR{}, Rt{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      k.R.m[i][j] = e.rotation.m[i][j].value();
      dR.m[i][j] = math::derivative(e.rotation.m[i][j]);
      for (int c = 0; c < kOrder; ++c) Rt.m[j][i].c[c] = e.rotation.m[i][j].c[c];
    }
  const num::Mat3<J3> W = num::mul<J3>(dR, Rt);
  const J3 wx = 0.5 * (W.m[2][1] - W.m[1][2]), wy = 0.5 * (W.m[0][2] - W.m[2][0]), wz = 0.5 * (W.m[1][0] - W.m[0][1]);
  k.omega = {wx.derivative(0), wy.derivative(0), wz.derivative(0)};
  k.domega = {wx.derivative(1), wy.derivative(1), wz.derivative(1)};
  k.ddomega = {wx.derivative(2), wy.derivative(2), wz.derivative(2)};
  return k;
}

}  // namespace cograsp::path
