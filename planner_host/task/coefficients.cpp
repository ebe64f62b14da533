#include "planner_host/task/coefficients.hpp"

#include <cmath>

namespace cograsp::task {

Vec6d PathPoint::torque(int r, double z, double dz) const {
  const RobotCoefficients& c = robots[r];
  const double rz = std::sqrt(std::max(z, 0.0));
  Vec6d t{};
  for (int j = 0; j < 6; ++j) t[j] = c.a[j] * dz + c.b[j] * z + c.c[j] + c.d[j] * rz;
  return t;
}

double PathPoint::power(double z, double dz) const {
  const double rz = std::sqrt(std::max(z, 0.0));
  return power_a * dz * rz + power_b * z * rz + power_c * rz + power_d * z;
}

double PathPoint::friction_cone(int r, double z, double dz) const {
  const RobotCoefficients& c = robots[r];
  return c.a_mu * dz * dz + (c.b_mu1 * z + c.b_mu2) * dz + c.c_mu1 * z * z + c.c_mu2 * z + c.c_mu3;
}

void friction_cone_coefficients(RobotCoefficients& r, double mu) {
  const ForceCoefficients &N = r.normal, &T1 = r.tangential1, &T2 = r.tangential2;
  const double m2 = mu * mu;
  r.a_mu = T1.a * T1.a + T2.a * T2.a - m2 * N.a * N.a;
  r.b_mu1 = 2 * (T1.a * T1.b + T2.a * T2.b - m2 * N.a * N.b);
  r.b_mu2 = 2 * (T1.a * T1.c + T2.a * T2.c - m2 * N.a * N.c);
  r.c_mu1 = T1.b * T1.b + T2.b * T2.b - m2 * N.b * N.b;
  r.c_mu2 = 2 * (T1.b * T1.c + T2.b * T2.c - m2 * N.b * N.c);
  r.c_mu3 = T1.c * T1.c + T2.c * T2.c - m2 * N.c * N.c;
}

}  // namespace cograsp::task
