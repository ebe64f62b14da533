// Conversions between fixed point and double: host side and tests only, never in the control path
// (the firmware symbol checks prove that no floating point reaches the image).
#pragma once

#include <cmath>

#include "firmware/num/fixed.hpp"

namespace cograsp::num {

template <int F, std::int32_t L, std::int32_t H>
double to_double(Fixed<F, L, H> x) {
  return std::ldexp(static_cast<double>(x.raw), -F);
}

template <int F, std::int64_t L, std::int64_t H>
double to_double(Wide<F, L, H> x) {
  return std::ldexp(static_cast<double>(x.raw), -F);
}

// Rounded to nearest, saturated at the format's limits (NaN maps to 0).
template <int F>
Fixed<F> to_fixed(double v) {
  if (std::isnan(v)) return Fixed<F>{0};
  const double scaled = std::nearbyint(std::ldexp(v, F));
  if (scaled >= 2147483647.0) return Fixed<F>::max();
  if (scaled <= -2147483648.0) return Fixed<F>::min();
  return Fixed<F>{static_cast<std::int32_t>(scaled)};
}

// The same for a fixed-point type given as a type (for generic test code).
template <class T>
T to_fixed_as(double v) {
  return T::from_raw(to_fixed<T::fraction_bits>(v).raw);
}

}  // namespace cograsp::num
