// ScalarOps for double: the host instantiation of the generic algorithms.
// Never included by the controller image (checked by the firmware symbol tests).
#pragma once

#include <cmath>

#include "firmware/num/scalar.hpp"

namespace cograsp::num {

template <>
struct ScalarOps<double> {
  template <class Out>
  static SinCos<Out> sin_cos(double a) {
    return {std::sin(a), std::cos(a)};
  }
  static constexpr double half(double x) { return 0.5 * x; }
  static constexpr double select(bool c, double a, double b) { return c ? a : b; }
  static constexpr int sign(double x) { return (x > 0.0) - (x < 0.0); }
  static constexpr double zero() { return 0.0; }
  static constexpr double one() { return 1.0; }
  static constexpr double div(double a, double b) { return a / b; }
};

}  // namespace cograsp::num
