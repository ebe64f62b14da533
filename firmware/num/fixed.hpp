// Fixed-point numbers whose Q format is part of the type.
//
// Fixed<F> is a signed 32-bit value with F fraction bits (Q(31-F).F): value = raw / 2^F.
// Wide<F> is the exact 64-bit result of a product (fraction bits add up) or of sums of products.
// The rules, everywhere:
//   - sums and differences of one format saturate at the format's limits, they never wrap;
//   - a product is exact (Wide), and becomes a Fixed again only through num::narrow<Fixed<G>>, which
//     rounds to nearest (ties toward +inf) and saturates;
//   - formats never mix implicitly: Fixed<20> + Fixed<24> does not compile.
// Division, square root and sine/cosine are in fixed_math.hpp. Conversions from and to double are
// host-only (fixed_host.hpp); `fixed_constant` makes constants at compile time only.
#pragma once

#include <cstdint>

#include "firmware/num/scalar.hpp"

namespace cograsp::num {

template <int F>
struct Fixed {
  static_assert(F >= 0 && F <= 31, "Fixed<F>: 0..31 fraction bits");
  static constexpr int fraction_bits = F;
  static constexpr std::int32_t raw_max = INT32_MAX;
  static constexpr std::int32_t raw_min = INT32_MIN;
  std::int32_t raw;

  static constexpr Fixed from_raw(std::int32_t r) { return Fixed{r}; }
  static constexpr Fixed max() { return Fixed{raw_max}; }
  static constexpr Fixed min() { return Fixed{raw_min}; }

  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw == b.raw; }
  friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw < b.raw; }
  friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw > b.raw; }
  friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw <= b.raw; }
  friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw >= b.raw; }
};

template <int F>
struct Wide {
  static_assert(F >= 0 && F <= 62, "Wide<F>: 0..62 fraction bits");
  static constexpr int fraction_bits = F;
  std::int64_t raw;
};

namespace detail {

// x in 32 bits when it fits; otherwise the limit on its side. Written as "the high word is the low
// word's sign extension" because that compiles to four Thumb-2 instructions (two 64-bit compares
// took eleven).
constexpr std::int32_t saturate32(std::int64_t x) {
  const auto low = static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(x)));
  const auto high = static_cast<std::int32_t>(x >> 32);
  return high == (low >> 31) ? low : (high >> 31) ^ INT32_MAX;
}

// a + b and a - b saturated to 32 bits: the DSP extension's QADD / QSUB on the Cortex-M4 and M7 (one
// instruction), the same result by overflow test elsewhere and in constant expressions.
constexpr std::int32_t add_saturating32(std::int32_t a, std::int32_t b) {
#if defined(__ARM_FEATURE_DSP)
  if (!__builtin_is_constant_evaluated()) return __builtin_arm_qadd(a, b);
#endif
  std::int32_t s = 0;
  return __builtin_add_overflow(a, b, &s) ? (a >> 31) ^ INT32_MAX : s;
}

constexpr std::int32_t sub_saturating32(std::int32_t a, std::int32_t b) {
#if defined(__ARM_FEATURE_DSP)
  if (!__builtin_is_constant_evaluated()) return __builtin_arm_qsub(a, b);
#endif
  std::int32_t s = 0;
  return __builtin_sub_overflow(a, b, &s) ? (a >> 31) ^ INT32_MAX : s;
}

constexpr std::int64_t add_saturating64(std::int64_t a, std::int64_t b) {
  std::int64_t s = 0;
  const bool overflow = __builtin_add_overflow(a, b, &s);
  return overflow ? (a < 0 ? INT64_MIN : INT64_MAX) : s;
}

constexpr std::int64_t sub_saturating64(std::int64_t a, std::int64_t b) {
  std::int64_t s = 0;
  const bool overflow = __builtin_sub_overflow(a, b, &s);
  return overflow ? (a < 0 ? INT64_MIN : INT64_MAX) : s;
}

// x / 2^shift rounded to nearest (ties toward +inf), saturated to 32 bits; a negative shift
// multiplies by 2^-shift with saturation.
constexpr std::int32_t rescale(std::int64_t x, int shift) {
  if (shift > 0) {
    const std::int64_t half = std::int64_t{1} << (shift - 1);
    return saturate32(add_saturating64(x, half) >> shift);
  }
  const int up = -shift;
  const std::int64_t limit = INT64_MAX >> up;  // |x| beyond this would overflow the shift
  const std::int64_t clamped = x > limit ? limit : (x < -limit ? -limit : x);
  return saturate32(clamped * (std::int64_t{1} << up));
}

}  // namespace detail

template <int F>
constexpr Fixed<F> operator+(Fixed<F> a, Fixed<F> b) {
  return Fixed<F>{detail::add_saturating32(a.raw, b.raw)};
}

template <int F>
constexpr Fixed<F> operator-(Fixed<F> a, Fixed<F> b) {
  return Fixed<F>{detail::sub_saturating32(a.raw, b.raw)};
}

template <int F>
constexpr Fixed<F> operator-(Fixed<F> a) {
  return Fixed<F>{detail::sub_saturating32(0, a.raw)};
}

template <int F>
constexpr Fixed<F>& operator+=(Fixed<F>& a, Fixed<F> b) {
  return a = a + b;
}

template <int F>
constexpr Fixed<F>& operator-=(Fixed<F>& a, Fixed<F> b) {
  return a = a - b;
}

// The exact product: fraction bits add up.
template <int A, int B>
constexpr Wide<A + B> operator*(Fixed<A> a, Fixed<B> b) {
  return Wide<A + B>{std::int64_t{a.raw} * std::int64_t{b.raw}};
}

template <int F>
constexpr Wide<F> operator+(Wide<F> a, Wide<F> b) {
  return Wide<F>{detail::add_saturating64(a.raw, b.raw)};
}

template <int F>
constexpr Wide<F> operator-(Wide<F> a, Wide<F> b) {
  return Wide<F>{detail::sub_saturating64(a.raw, b.raw)};
}

template <int F>
constexpr Wide<F> operator-(Wide<F> a) {
  return Wide<F>{detail::sub_saturating64(0, a.raw)};
}

template <int G, int F>
struct Narrow<Fixed<G>, Wide<F>> {
  static constexpr Fixed<G> apply(Wide<F> x) { return Fixed<G>{detail::rescale(x.raw, F - G)}; }
};

template <int G, int F>
struct Narrow<Fixed<G>, Fixed<F>> {
  static constexpr Fixed<G> apply(Fixed<F> x) { return Fixed<G>{detail::rescale(x.raw, F - G)}; }
};

namespace detail {
// Not constexpr on purpose: reaching it in a constant expression is a compile error.
void fixed_constant_out_of_range();
}  // namespace detail

// A constant known at compile time (consteval: no floating point reaches the image).
template <int F>
consteval Fixed<F> fixed_constant(double value) {
  const double scaled = value * static_cast<double>(std::int64_t{1} << F);
  const double rounded = scaled < 0 ? scaled - 0.5 : scaled + 0.5;
  if (rounded >= 2147483648.0 || rounded < -2147483648.0) detail::fixed_constant_out_of_range();
  return Fixed<F>{static_cast<std::int32_t>(rounded)};
}

}  // namespace cograsp::num
