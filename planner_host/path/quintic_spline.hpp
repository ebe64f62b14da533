// An interpolating spline of degree 5 in R^3: C^4 at the knots, passing through every value, with
// second and third derivatives zero at both ends (a path that starts and ends straight). Four times
// continuously differentiable, so that the joint jerk q''' along the path is continuous.
#pragma once

#include <array>
#include <vector>

#include "firmware/num/vec3.hpp"
#include "planner_host/math/jet.hpp"

namespace cograsp::path {

class QuinticSpline {
 public:
  // knots strictly increasing, one value per knot, at least two.
  QuinticSpline(std::vector<double> knots, const std::vector<num::Vec3<double>>& values);

  // The Taylor expansion of the spline at s (order N <= 5 is exact within a segment).
  template <int N>
  num::Vec3<math::Jet<N>> expand(double s) const;

  const std::vector<double>& knots() const { return knots_; }

 private:
  int segment_of(double s) const;
  std::vector<double> knots_;
  // coefficients_[k][d][j]: segment k, coordinate d, power j of t = (s - s_k) / h_k.
  std::vector<std::array<std::array<double, 6>, 3>> coefficients_;
};

template <int N>
num::Vec3<math::Jet<N>> QuinticSpline::expand(double s) const {
  const int k = segment_of(s);
  const double h = knots_[k + 1] - knots_[k];
  math::Jet<N> t = math::Jet<N>::variable((s - knots_[k]) / h);
  if constexpr (N >= 1) t.c[1] = 1.0 / h;
  num::Vec3<math::Jet<N>> out{};
  for (int d = 0; d < 3; ++d) {
    math::Jet<N> p = math::Jet<N>::constant(coefficients_[k][d][5]);
    for (int j = 4; j >= 0; --j) p = p * t + math::Jet<N>::constant(coefficients_[k][d][j]);
    out[d] = p;
  }
  return out;
}

}  // namespace cograsp::path
