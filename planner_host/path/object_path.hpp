// The object's path: position and orientation as functions of s in [0, 1] (eq. 15), both quintic
// splines through the waypoints (the orientation as a rotation vector relative to the first
// waypoint, R(s) = R_0 Exp(φ(s))), parameterised by chord length with rotations weighted by a
// length per radian. Gives r_S and its derivatives, and ω_S(s), ω_S', ω_S'' of eq. (16).
#pragma once

#include <vector>

#include "planner_host/math/so3.hpp"
#include "planner_host/path/quintic_spline.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::path {

// The object pose expanded in s to order N: r_S(s0 + e), R_IS(s0 + e).
template <int N>
struct PoseExpansion {
  num::Vec3<math::Jet<N>> position;
  num::Mat3<math::Jet<N>> rotation;
};

// The pose at the expansion point itself.
template <int N>
scenario::Pose value_of(const PoseExpansion<N>& e) {
  scenario::Pose p{};
  for (int a = 0; a < 3; ++a) {
    p.origin[a] = e.position[a].value();
    for (int b = 0; b < 3; ++b) p.rotation.m[a][b] = e.rotation.m[a][b].value();
  }
  return p;
}

// What the object's Newton–Euler equations (18) need at one s.
struct ObjectKinematics {
  math::Vec3 r, dr, ddr, dddr;        // r_S and its first three derivatives in s
  math::Mat3 R;                       // R_IS
  math::Vec3 omega, domega, ddomega;  // ω_S(s) (world): R' = [ω]x R, and its derivatives in s
};

class ObjectPath {
 public:
  // Throws io::InputError (naming the scenario file) for waypoints that turn by π or more from the first.
  ObjectPath(const scenario::PathSpec& spec, const std::string& scenario_file);

  static constexpr int kOrder = 4;
  PoseExpansion<kOrder> expand(double s) const;
  ObjectKinematics kinematics(double s) const;

  double length_m() const { return length_m_; }          // of the position curve
  double rotation_rad() const { return rotation_rad_; }  // largest angle from the start orientation
  const std::vector<double>& knots() const { return position_.knots(); }

 private:
  math::Mat3 R0_;
  QuinticSpline position_;
  QuinticSpline rotation_;
  double length_m_ = 0;
  double rotation_rad_ = 0;
};

}  // namespace cograsp::path
