#include "planner_host/robot/rigid_body.hpp"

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

}  // namespace cograsp::robot
