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
  static double shift_down(double x, int n) { return std::ldexp(x, -n); }
  static constexpr double select(bool c, double a, double b) { return c ? a : b; }
  static constexpr int sign(double x) { return (x > 0.0) - (x < 0.0); }
  static constexpr double zero() { return 0.0; }
  static constexpr double one() { return 1.0; }
  static constexpr double div(double a, double b) { return a / b; }
};

template <>
struct Constant<double> {
  static consteval double make(double v) { return v; }
};

template <>
struct Divide<double, double, double> {
  static constexpr double apply(double a, double b) { return a / b; }
};

template <>
struct SquareRoot<double, double> {
  static double apply(double x) { return std::sqrt(x); }
};

}  // namespace cograsp::num
