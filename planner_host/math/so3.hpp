// Rotations on the host: the exponential map (for double and for Jet, so that an orientation path
// R(s) = R0 Exp(φ(s)) can be expanded in s), its inverse, and roll-pitch-yaw.
#pragma once

#include <cmath>

#include "firmware/num/mat3.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/math/jet.hpp"

namespace cograsp::math {

using Vec3 = num::Vec3<double>;
using Mat3 = num::Mat3<double>;

inline Mat3 identity() {
  return num::identity3(1.0);
}

template <class T>
num::Mat3<T> skew(const num::Vec3<T>& v) {
  const T o = num::zero<T>();
  return {{{o, -v.z, v.y}, {v.z, o, -v.x}, {-v.y, v.x, o}}};
}

inline Vec3 vee(const Mat3& W) {
  return {0.5 * (W.m[2][1] - W.m[1][2]), 0.5 * (W.m[0][2] - W.m[2][0]), 0.5 * (W.m[1][0] - W.m[0][1])};
}

namespace detail {

// A(x) = sin(√x)/√x and B(x) = (1 - cos √x)/x as functions of x = θ², smooth at 0.
inline void exp_coefficients(double x, double& A, double& B) {
  if (x < 1e-6) {
    A = 1 - x / 6 + x * x / 120;
    B = 0.5 - x / 24 + x * x / 720;
    return;
  }
  const double t = std::sqrt(x);
  A = std::sin(t) / t;
  B = (1 - std::cos(t)) / x;
}

template <int N>
void exp_coefficients(const Jet<N>& x, Jet<N>& A, Jet<N>& B) {
  if (x.c[0] < 1e-2) {
    // Power series in x: A = Σ (-x)^k/(2k+1)!, B = Σ (-x)^k/(2k+2)!; 12 terms reach 1e-2^12/24!.
    A = Jet<N>{};
    B = Jet<N>{};
    Jet<N> p = Jet<N>::constant(1.0);
    double fa = 1, fb = 2;  // (2k+1)!, (2k+2)!
    for (int k = 0; k < 12; ++k) {
      A += (1.0 / fa) * p;
      B += (1.0 / fb) * p;
      p = -1.0 * (p * x);
      fa *= (2 * k + 2) * (2 * k + 3);
      fb *= (2 * k + 3) * (2 * k + 4);
    }
    return;
  }
  const Jet<N> t = sqrt(x);
  Jet<N> s, c;
  sin_cos(t, s, c);
  A = s / t;
  B = (Jet<N>::constant(1.0) - c) / x;
}

}  // namespace detail

// Exp(φ) = I + A [φ]x + B [φ]x², Rodrigues' formula in the rotation vector φ.
template <class T>
num::Mat3<T> exp_so3(const num::Vec3<T>& phi) {
  const T x = phi.x * phi.x + phi.y * phi.y + phi.z * phi.z;
  T A{}, B{};
  detail::exp_coefficients(x, A, B);
  const num::Mat3<T> K = skew(phi);
  const num::Mat3<T> K2 = num::mul<T>(K, K);
  num::Mat3<T> R{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R.m[i][j] = (i == j ? num::one<T>() : num::zero<T>()) + A * K.m[i][j] + B * K2.m[i][j];
  return R;
}

// The rotation vector of R, |φ| <= π.
Vec3 log_so3(const Mat3& R);

// R = Rz(yaw) Ry(pitch) Rx(roll), the URDF / ROS convention.
Mat3 rotation_from_rpy(double roll, double pitch, double yaw);
Vec3 rpy_from_rotation(const Mat3& R);

// The angle of the rotation that takes A to B.
inline double rotation_angle_between(const Mat3& A, const Mat3& B) {
  const Vec3 phi = log_so3(num::transpose_mul<double>(A, B));
  return std::sqrt(num::dot(phi, phi));
}

}  // namespace cograsp::math
