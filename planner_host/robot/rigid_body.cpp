#include "planner_host/robot/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/model/mass_matrix.hpp"
#include "firmware/num/scalar_double.hpp"

namespace cograsp::robot {

using Mat3 = num::Mat3<double>;
using Vec3 = num::Vec3<double>;

model::BodyInertia<Q> zero_body() {
  return {0.0, Vec3::zero(), Mat3{}};
}

model::BodyInertia<Q> transform_body(const model::BodyInertia<Q>& body, const model::Pose<Q>& b_in_a) {
  const Mat3& R = b_in_a.rotation;
  return {body.mass, b_in_a.origin + R * body.com,
          num::mul<double>(num::mul<double>(R, body.inertia_com), num::transpose(R))};
}

model::BodyInertia<Q> combine(const model::BodyInertia<Q>& a, const model::BodyInertia<Q>& b) {
  const double m = a.mass + b.mass;
  if (m <= 0.0) return {0.0, Vec3::zero(), a.inertia_com + b.inertia_com};
  const Vec3 c = num::scale(1.0 / m, num::scale(a.mass, a.com) + num::scale(b.mass, b.com));
  // Parallel-axis theorem for each part about the joint centre of mass.
  const Vec3 da = a.com - c;
  const Vec3 db = b.com - c;
  Mat3 I = a.inertia_com + b.inertia_com;
  const Mat3 Sa = model::detail::point_inertia<double>(da, da);
  const Mat3 Sb = model::detail::point_inertia<double>(db, db);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) I.m[i][j] += a.mass * Sa.m[i][j] + b.mass * Sb.m[i][j];
  return {m, c, I};
}

std::array<double, 3> principal_moments(const num::Mat3<double>& I) {
  const auto& m = I.m;
  const double off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
  std::array<double, 3> e{m[0][0], m[1][1], m[2][2]};
  if (off == 0) {
    std::sort(e.begin(), e.end());
    return e;
  }
  // Smith's method: I = q 1 + p B with det B = 2 cos 3φ.
  const double q = (m[0][0] + m[1][1] + m[2][2]) / 3;
  const double p2 =
      (m[0][0] - q) * (m[0][0] - q) + (m[1][1] - q) * (m[1][1] - q) + (m[2][2] - q) * (m[2][2] - q) + 2 * off;
  const double p = std::sqrt(p2 / 6);
  num::Mat3<double> B = I;
  for (int i = 0; i < 3; ++i) B.m[i][i] -= q;
  for (auto& row : B.m)
    for (double& x : row) x /= p;
  const double det = B.m[0][0] * (B.m[1][1] * B.m[2][2] - B.m[1][2] * B.m[2][1]) -
                     B.m[0][1] * (B.m[1][0] * B.m[2][2] - B.m[1][2] * B.m[2][0]) +
                     B.m[0][2] * (B.m[1][0] * B.m[2][1] - B.m[1][1] * B.m[2][0]);
  const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
  const double largest = q + 2 * p * std::cos(phi), smallest = q + 2 * p * std::cos(phi + 2 * M_PI / 3);
  return {smallest, 3 * q - largest - smallest, largest};
}

std::string why_not_physical(const num::Mat3<double>& I, double tolerance) {
  for (const auto& row : I.m)
    for (const double x : row)
      if (!std::isfinite(x)) return "not a physical inertia: an entry is not a finite number";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      if (std::abs(I.m[i][j] - I.m[j][i]) > tolerance * (std::abs(I.m[i][j]) + std::abs(I.m[j][i]) + 1e-300))
        return "not a physical inertia: the tensor is not symmetric";
  const std::array<double, 3> e = principal_moments(I);
  const double tol = tolerance * std::max(1e-300, std::abs(e[2]));
  if (e[0] < -tol) return "not a physical inertia: a principal moment is negative (" + std::to_string(e[0]) + ")";
  if (e[2] > e[0] + e[1] + tol)
    return "not a physical inertia: the largest principal moment exceeds the sum of the other two (triangle "
           "inequality)";
  return "";
}

}  // namespace cograsp::robot
