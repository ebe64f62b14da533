#include "planner_host/math/so3.hpp"

#include <algorithm>

namespace cograsp::math {

Vec3 log_so3(const Mat3& R) {
  const double tr = R.m[0][0] + R.m[1][1] + R.m[2][2];
  const double c = std::clamp(0.5 * (tr - 1), -1.0, 1.0);
  const double theta = std::acos(c);
  const Vec3 w = vee(R);  // sin θ · axis
  if (theta < 1e-6) return num::scale(1.0 + theta * theta / 6, w);
  if (theta < M_PI - 1e-4) return num::scale(theta / std::sin(theta), w);
  // Near π: the axis from the symmetric part, R + I = 2 a aᵀ (+ O(π - θ)), its sign from vee(R).
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (R.m[i][i] > R.m[k][k]) k = i;
  Vec3 a{};
  const double d = std::sqrt(std::max(0.0, 0.5 * (R.m[k][k] + 1)));
  for (int i = 0; i < 3; ++i) a[i] = (i == k) ? d : 0.5 * (R.m[i][k] + R.m[k][i]) / (2 * d);
  const double n = std::sqrt(num::dot(a, a));
  a = num::scale(1.0 / n, a);
  if (num::dot(a, w) < 0) a = -a;
  return num::scale(theta, a);
}

Mat3 rotation_from_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch), cy = std::cos(yaw),
               sy = std::sin(yaw);
  return {{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
           {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
           {-sp, cp * sr, cp * cr}}};
}

Vec3 rpy_from_rotation(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R.m[2][0], -1.0, 1.0));
  return {std::atan2(R.m[2][1], R.m[2][2]), pitch, std::atan2(R.m[1][0], R.m[0][0])};
}

}  // namespace cograsp::math
