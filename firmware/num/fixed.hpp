// Fixed-point numbers whose Q format is part of the type.
//
// Fixed<F> is a signed 32-bit value with F fraction bits (Q(31-F).F): value = raw / 2^F.
// Wide<F, Lo, Hi> is the exact 64-bit result of a product (fraction bits add up) or of sums of
// products, with the interval [Lo, Hi] that its raw value is proven to lie in as part of its type.
// The rules, everywhere:
//   - sums and differences of one format saturate at the format's limits, they never wrap;
//   - a product is exact (Wide), and becomes a Fixed again only through num::narrow<Fixed<G>>, which
//     rounds to nearest (ties toward +inf) and saturates;
//   - a sum of wide values whose intervals add up inside 64 bits cannot overflow and is a plain
//     addition (on the Cortex-M one multiply-accumulate, SMLAL, per product); only where the
//     intervals leave 64 bits does it saturate. The same holds for the rounding in narrow and for
//     its saturation to 32 bits. Which case applies is decided at compile time from the types, so
//     the result is the same either way: the intervals only remove tests that cannot fire;
//   - formats never mix implicitly: Fixed<20> + Fixed<24> does not compile.
// Division, square root and sine/cosine are in fixed_math.hpp. Conversions from and to double are
// host-only (fixed_host.hpp); `fixed_constant` makes constants at compile time only.
#pragma once

#include <cstdint>

#include "firmware/num/scalar.hpp"

namespace cograsp::num {

// Fixed<F, Lo, Hi>: a format whose raw value is kept in [Lo, Hi] (all of 32 bits unless a quantity
// is known to be smaller, like the entries of a rotation). Every operation that makes a value of a
// bounded format clamps it to [Lo, Hi], so the bound is an invariant the products can rely on.
template <int F, std::int32_t Lo = INT32_MIN, std::int32_t Hi = INT32_MAX>
struct Fixed {
  static_assert(F >= 0 && F <= 31, "Fixed<F>: 0..31 fraction bits");
  static_assert(Lo < 0 && Hi > 0, "Fixed<F, Lo, Hi>: the interval must hold 0 and values of both signs");
  static constexpr int fraction_bits = F;
  static constexpr std::int32_t raw_max = Hi;
  static constexpr std::int32_t raw_min = Lo;
  static constexpr bool bounded = Lo != INT32_MIN || Hi != INT32_MAX;
  std::int32_t raw;

  // From a raw value of any origin (a table, a bus, a test): clamped to [Lo, Hi].
  static constexpr Fixed from_raw(std::int32_t r) {
    if constexpr (bounded)
      return Fixed{r < Lo ? Lo : (r > Hi ? Hi : r)};
    else
      return Fixed{r};
  }
  static constexpr Fixed max() { return Fixed{raw_max}; }
  static constexpr Fixed min() { return Fixed{raw_min}; }

  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw == b.raw; }
  friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw < b.raw; }
  friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw > b.raw; }
  friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw <= b.raw; }
  friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw >= b.raw; }
};

template <int F, std::int64_t Lo = INT64_MIN, std::int64_t Hi = INT64_MAX>
struct Wide {
  static_assert(F >= 0 && F <= 62, "Wide<F>: 0..62 fraction bits");
  static_assert(Lo <= Hi, "Wide<F, Lo, Hi>: an empty interval");
  static constexpr int fraction_bits = F;
  static constexpr std::int64_t lo = Lo;  // raw is proven to lie in [lo, hi]
  static constexpr std::int64_t hi = Hi;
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
    // floor(x / 2^shift) plus the first bit shifted out: round(x / 2^shift) without forming
    // x + 1/2, which leaves 64 bits when x is near its top.
    return saturate32((x >> shift) + ((x >> (shift - 1)) & 1));
  }
  const int up = -shift;
  const std::int64_t limit = INT64_MAX >> up;  // |x| beyond this would overflow the shift
  const std::int64_t clamped = x > limit ? limit : (x < -limit ? -limit : x);
  return saturate32(clamped * (std::int64_t{1} << up));
}

// The interval of a sum or difference of two wide values, and whether it stays inside 64 bits.
struct WideRange {
  std::int64_t lo, hi;
  bool exact;
};

constexpr bool add_fits64(std::int64_t a, std::int64_t b) {
  return b < 0 ? a >= INT64_MIN - b : a <= INT64_MAX - b;
}

constexpr bool sub_fits64(std::int64_t a, std::int64_t b) {
  return b < 0 ? a <= INT64_MAX + b : a >= INT64_MIN + b;
}

constexpr WideRange sum_range(std::int64_t lo1, std::int64_t hi1, std::int64_t lo2, std::int64_t hi2) {
  if (!add_fits64(lo1, lo2) || !add_fits64(hi1, hi2)) return {INT64_MIN, INT64_MAX, false};
  return {lo1 + lo2, hi1 + hi2, true};
}

constexpr WideRange difference_range(std::int64_t lo1, std::int64_t hi1, std::int64_t lo2, std::int64_t hi2) {
  if (!sub_fits64(lo1, hi2) || !sub_fits64(hi1, lo2)) return {INT64_MIN, INT64_MAX, false};
  return {lo1 - hi2, hi1 - lo2, true};
}

// x (known to lie in [Lo, Hi]) / 2^Shift, rounded, into a format's [OL, OH]: the same result as
// rescale followed by the clamp, for every such x. The rounding addition is plain when it cannot
// leave 64 bits, and the saturation and the clamp are left out when the shifted interval fits.
template <int Shift, std::int64_t Lo, std::int64_t Hi, std::int32_t OL, std::int32_t OH>
constexpr std::int32_t rescale_in(std::int64_t x) {
  auto clamp = [](std::int32_t v) { return v < OL ? OL : (v > OH ? OH : v); };
  if constexpr (Shift == 0 && Lo >= OL && Hi <= OH) {
    return static_cast<std::int32_t>(x);  // the same format, or a wider interval: nothing to do
  } else if constexpr (Shift > 0) {
    constexpr std::int64_t half = std::int64_t{1} << (Shift - 1);
    if constexpr (Hi <= INT64_MAX - half) {
      const std::int64_t y = (x + half) >> Shift;
      constexpr std::int64_t y_lo = (Lo + half) >> Shift, y_hi = (Hi + half) >> Shift;
      if constexpr (y_lo >= OL && y_hi <= OH)
        return static_cast<std::int32_t>(y);
      else if constexpr (y_lo >= INT32_MIN && y_hi <= INT32_MAX)
        return clamp(static_cast<std::int32_t>(y));
      else
        return clamp(saturate32(y));
    } else {
      return clamp(rescale(x, Shift));
    }
  } else {
    return clamp(rescale(x, Shift));
  }
}

constexpr bool fits32(std::int64_t x) {
  return x >= INT32_MIN && x <= INT32_MAX;
}

// x (a value in 32 bits) clamped to a format's [L, H]; nothing for a full-range format.
template <std::int32_t L, std::int32_t H>
constexpr std::int32_t clamp_to(std::int32_t x) {
  if constexpr (L == INT32_MIN && H == INT32_MAX)
    return x;
  else
    return x < L ? L : (x > H ? H : x);
}

}  // namespace detail

// Sums and differences: QADD/QSUB for full-range formats; for a bounded format whose interval
// doubled still fits 32 bits, a plain operation and the clamp.
template <int F, std::int32_t L, std::int32_t H>
constexpr Fixed<F, L, H> operator+(Fixed<F, L, H> a, Fixed<F, L, H> b) {
  if constexpr (detail::fits32(2 * std::int64_t{L}) && detail::fits32(2 * std::int64_t{H}))
    return {detail::clamp_to<L, H>(a.raw + b.raw)};
  else
    return {detail::clamp_to<L, H>(detail::add_saturating32(a.raw, b.raw))};
}

template <int F, std::int32_t L, std::int32_t H>
constexpr Fixed<F, L, H> operator-(Fixed<F, L, H> a, Fixed<F, L, H> b) {
  if constexpr (detail::fits32(std::int64_t{L} - H) && detail::fits32(std::int64_t{H} - L))
    return {detail::clamp_to<L, H>(a.raw - b.raw)};
  else
    return {detail::clamp_to<L, H>(detail::sub_saturating32(a.raw, b.raw))};
}

template <int F, std::int32_t L, std::int32_t H>
constexpr Fixed<F, L, H> operator-(Fixed<F, L, H> a) {
  if constexpr (L > INT32_MIN)
    return {detail::clamp_to<L, H>(-a.raw)};
  else
    return {detail::clamp_to<L, H>(detail::sub_saturating32(0, a.raw))};
}

template <int F, std::int32_t L, std::int32_t H>
constexpr Fixed<F, L, H>& operator+=(Fixed<F, L, H>& a, Fixed<F, L, H> b) {
  return a = a + b;
}

template <int F, std::int32_t L, std::int32_t H>
constexpr Fixed<F, L, H>& operator-=(Fixed<F, L, H>& a, Fixed<F, L, H> b) {
  return a = a - b;
}

namespace detail {

// The interval of a product of two values in [l1, h1] and [l2, h2]: the extremes are at corners.
constexpr std::int64_t product_min(std::int64_t l1, std::int64_t h1, std::int64_t l2, std::int64_t h2) {
  const std::int64_t c[4] = {l1 * l2, l1 * h2, h1 * l2, h1 * h2};
  std::int64_t m = c[0];
  for (std::int64_t v : c) m = v < m ? v : m;
  return m;
}

constexpr std::int64_t product_max(std::int64_t l1, std::int64_t h1, std::int64_t l2, std::int64_t h2) {
  const std::int64_t c[4] = {l1 * l2, l1 * h2, h1 * l2, h1 * h2};
  std::int64_t m = c[0];
  for (std::int64_t v : c) m = v > m ? v : m;
  return m;
}

}  // namespace detail

// The exact product: fraction bits add up, and so do the operands' intervals (full range:
// [INT32_MIN INT32_MAX, INT32_MIN^2]).
template <int A, std::int32_t L1, std::int32_t H1, int B, std::int32_t L2, std::int32_t H2>
constexpr auto operator*(Fixed<A, L1, H1> a, Fixed<B, L2, H2> b) {
  return Wide<A + B, detail::product_min(L1, H1, L2, H2), detail::product_max(L1, H1, L2, H2)>{std::int64_t{a.raw} *
                                                                                               std::int64_t{b.raw}};
}

template <int F, std::int64_t L1, std::int64_t H1, std::int64_t L2, std::int64_t H2>
constexpr auto operator+(Wide<F, L1, H1> a, Wide<F, L2, H2> b) {
  constexpr detail::WideRange r = detail::sum_range(L1, H1, L2, H2);
  if constexpr (r.exact)
    return Wide<F, r.lo, r.hi>{a.raw + b.raw};
  else
    return Wide<F>{detail::add_saturating64(a.raw, b.raw)};
}

template <int F, std::int64_t L1, std::int64_t H1, std::int64_t L2, std::int64_t H2>
constexpr auto operator-(Wide<F, L1, H1> a, Wide<F, L2, H2> b) {
  constexpr detail::WideRange r = detail::difference_range(L1, H1, L2, H2);
  if constexpr (r.exact)
    return Wide<F, r.lo, r.hi>{a.raw - b.raw};
  else
    return Wide<F>{detail::sub_saturating64(a.raw, b.raw)};
}

template <int F, std::int64_t L, std::int64_t H>
constexpr auto operator-(Wide<F, L, H> a) {
  if constexpr (L > INT64_MIN)
    return Wide<F, -H, -L>{-a.raw};
  else
    return Wide<F>{detail::sub_saturating64(0, a.raw)};
}

template <int G, std::int32_t OL, std::int32_t OH, int F, std::int64_t L, std::int64_t H>
struct Narrow<Fixed<G, OL, OH>, Wide<F, L, H>> {
  static constexpr Fixed<G, OL, OH> apply(Wide<F, L, H> x) { return {detail::rescale_in<F - G, L, H, OL, OH>(x.raw)}; }
};

template <int G, std::int32_t OL, std::int32_t OH, int F, std::int32_t L, std::int32_t H>
struct Narrow<Fixed<G, OL, OH>, Fixed<F, L, H>> {
  static constexpr Fixed<G, OL, OH> apply(Fixed<F, L, H> x) { return {detail::rescale_in<F - G, L, H, OL, OH>(x.raw)}; }
};

namespace detail {
// Not constexpr on purpose: reaching it in a constant expression is a compile error.
void fixed_constant_out_of_range();
}  // namespace detail

// A constant known at compile time (consteval: no floating point reaches the image); a value
// outside the format's interval does not compile.
template <int F, std::int32_t L = INT32_MIN, std::int32_t H = INT32_MAX>
consteval Fixed<F, L, H> fixed_constant(double value) {
  const double scaled = value * static_cast<double>(std::int64_t{1} << F);
  const double rounded = scaled < 0 ? scaled - 0.5 : scaled + 0.5;
  if (rounded >= static_cast<double>(H) + 1.0 || rounded < static_cast<double>(L))
    detail::fixed_constant_out_of_range();
  return Fixed<F, L, H>{static_cast<std::int32_t>(rounded)};
}

}  // namespace cograsp::num
