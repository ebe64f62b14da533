// Division, square root, sine and cosine on fixed-point values, in constant time: fixed iteration
// counts, no tables, no data-dependent branches (selections compile to conditional moves), no
// hidden state. Error bounds are measured in tests/unit/num/fixed_math_test.cpp.
#pragma once

#include <bit>

#include "firmware/num/fixed.hpp"

namespace cograsp::num {

namespace detail {

// round(n / d) for n < 2^63, d < 2^31, as an unsigned value (ties up; 2^32 - 1 when the quotient
// is 2^32 or more, d == 0 included; 0 / 0 = 0).
//
// Long division in two 16-bit quotient digits on 32-bit hardware division (Hacker's Delight,
// divlu): normalise d by its leading zeros, estimate each digit from the divisor's top half, then
// correct it at most twice. Both corrections are always evaluated (selected, not branched), so the
// instruction count is fixed; on the Cortex-M4/M7 this is two UDIV and about sixty other
// instructions, where one quotient bit per step took eleven hundred.
constexpr std::uint64_t divide_rounded(std::uint64_t n, std::uint64_t d) {
  constexpr std::uint64_t b = 1u << 16;
  const bool too_large = (n >> 32) >= d;  // quotient >= 2^32 (includes d == 0)
  const auto divisor = static_cast<std::uint32_t>(too_large ? 1u : d);
  const std::uint64_t dividend = too_large ? 0u : n;
  const int s = std::countl_zero(divisor);
  const std::uint32_t v = divisor << s, vn1 = v >> 16, vn0 = v & 0xFFFFu;
  const std::uint64_t un = dividend << s;  // < v 2^32: the quotient fits 32 bits
  const auto un32 = static_cast<std::uint32_t>(un >> 32), un10 = static_cast<std::uint32_t>(un);
  const std::uint32_t un1 = un10 >> 16, un0 = un10 & 0xFFFFu;
  auto digit = [&](std::uint32_t top, std::uint32_t next) {
    std::uint32_t q = top / vn1, rhat = top - q * vn1;
    bool again = true;
    for (int i = 0; i < 2; ++i) {
      const bool fix = again && (q >= b || std::uint64_t{q} * vn0 > ((std::uint64_t{rhat} << 16) | next));
      q -= fix ? 1u : 0u;
      rhat += fix ? vn1 : 0u;
      again = fix && rhat < b;
    }
    return q;
  };
  const std::uint32_t q1 = digit(un32, un1);
  const std::uint32_t un21 = (un32 << 16) + un1 - q1 * v;  // modulo 2^32, exact by construction
  const std::uint32_t q0 = digit(un21, un0);
  const std::uint32_t r = ((un21 << 16) + un0 - q0 * v) >> s;
  const std::uint64_t q = (std::uint64_t{q1} << 16) + q0 + (2 * std::uint64_t{r} >= d ? 1u : 0u);
  return n == 0 ? 0 : (too_large ? 0xFFFFFFFFu : q);
}

// round(sqrt(n)) for any 64-bit n, bit pair by bit pair.
constexpr std::uint64_t sqrt_rounded(std::uint64_t n) {
  std::uint64_t rem = n;
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  for (int i = 0; i < 32; ++i) {
    const std::uint64_t t = root + bit;
    const bool take = rem >= t;
    rem -= take ? t : 0;
    root = (root >> 1) + (take ? bit : 0);
    bit >>= 2;
  }
  return root + (rem > root ? 1u : 0u);  // n - root^2 = rem; round up iff rem >= root + 1/4
}

constexpr std::int32_t apply_sign(std::uint64_t magnitude, bool negative) {
  const std::int64_t m = static_cast<std::int64_t>(magnitude > 0x80000000u ? 0x80000000u : magnitude);
  return saturate32(negative ? -m : m);
}

}  // namespace detail

// a / b in the format Out, rounded to nearest (ties away from zero), saturated; x / 0 saturates
// toward the sign of x, 0 / 0 = 0.
template <int Out, int A, std::int32_t LA, std::int32_t HA, int B, std::int32_t LB, std::int32_t HB>
constexpr Fixed<Out> div(Fixed<A, LA, HA> a, Fixed<B, LB, HB> b) {
  constexpr int shift = Out - A + B;
  static_assert(shift >= 0 && shift <= 32, "div: choose Out so that 0 <= Out - A + B <= 32");
  const bool negative = (a.raw < 0) != (b.raw < 0);
  const std::uint64_t n = static_cast<std::uint64_t>(a.raw < 0 ? -std::int64_t{a.raw} : a.raw) << shift;
  const std::uint64_t d = static_cast<std::uint64_t>(b.raw < 0 ? -std::int64_t{b.raw} : b.raw);
  // |b.raw| = 2^31 only for INT32_MIN; halve both so that d < 2^31 (exact: n stays even).
  const bool big = d >> 31;
  return Fixed<Out>{detail::apply_sign(detail::divide_rounded(big ? n >> 1 : n, big ? d >> 1 : d), negative)};
}

// sqrt(x) in the format Out, rounded to nearest; 0 for x <= 0.
template <int Out, int F, std::int32_t L, std::int32_t H>
constexpr Fixed<Out> sqrt(Fixed<F, L, H> x) {
  constexpr int shift = 2 * Out - F;
  static_assert(shift >= 0 && shift <= 32, "sqrt: choose Out so that 0 <= 2 Out - F <= 32");
  const std::uint64_t n = static_cast<std::uint64_t>(x.raw < 0 ? 0 : x.raw) << shift;
  return Fixed<Out>{detail::saturate32(static_cast<std::int64_t>(detail::sqrt_rounded(n)))};
}

namespace detail {

// round(2^(64 - F) / (2 pi)): multiplies an angle's raw value into its phase, 2^64 per turn.
template <int F>
consteval std::uint64_t phase_per_raw() {
  const long double two_pi = 6.283185307179586476925286766559L;
  long double k = 1.0L;
  for (int i = 0; i < 64 - F; ++i) k *= 2.0L;
  return static_cast<std::uint64_t>(k / two_pi + 0.5L);
}

constexpr std::int64_t mul_q31(std::int64_t a, std::int64_t b) {
  return (a * b + (std::int64_t{1} << 30)) >> 31;
}

}  // namespace detail

// sin and cos of an angle in the format Out (at most 30 fraction bits so that 1 is representable).
//
// The angle becomes a phase modulo one turn (2^64 per turn: this modular wrap is the range
// reduction, not an overflow), split into a quadrant and r in [-pi/4, pi/4) in Q1.31, where
// near-minimax polynomials give sin r = r + r^3 P(r^2) and cos r = 1 + r^2 Q(r^2)
// (scripts/tools/trig_coefficients.py; approximation error below 1.4e-11).
template <int Out, int F, std::int32_t L, std::int32_t H>
constexpr SinCos<Fixed<Out>> sin_cos(Fixed<F, L, H> angle) {
  static_assert(Out <= 30, "sin_cos: the output format must hold 1");
  const std::uint64_t phase =
      static_cast<std::uint64_t>(static_cast<std::int64_t>(angle.raw)) * detail::phase_per_raw<F>();
  // Centre each quadrant on its axis (+1/8 turn) and round the 2^-34-turn position (+2^29).
  const std::uint64_t p = phase + (std::uint64_t{1} << 61) + (std::uint64_t{1} << 29);
  const unsigned quadrant = static_cast<unsigned>(p >> 62);
  const std::int64_t t = static_cast<std::int64_t>((p >> 30) & 0xFFFFFFFFu) - (std::int64_t{1} << 31);
  constexpr std::int64_t quarter_pi_q31 = 1686629713;  // round(pi/4 * 2^31)
  const std::int64_t r = detail::mul_q31(t, quarter_pi_q31);
  const std::int64_t z = detail::mul_q31(r, r);

  std::int64_t ps = 5852;  // P, highest degree first, Q1.31
  ps = -426063 + detail::mul_q31(ps, z);
  ps = 17895694 + detail::mul_q31(ps, z);
  ps = -357913941 + detail::mul_q31(ps, z);
  const std::int64_t s = r + detail::mul_q31(detail::mul_q31(r, z), ps);

  std::int64_t qc = -585;  // Q, highest degree first, Q1.31
  qc = 53257 + detail::mul_q31(qc, z);
  qc = -2982615 + detail::mul_q31(qc, z);
  qc = 89478485 + detail::mul_q31(qc, z);
  qc = -1073741824 + detail::mul_q31(qc, z);
  const std::int64_t c = (std::int64_t{1} << 31) + detail::mul_q31(z, qc);

  // Quadrant k turns (s, c) into (sin, cos): k=0 (s, c), 1 (c, -s), 2 (-s, -c), 3 (-c, s).
  const bool swap = quadrant & 1u;
  const bool negate_sin = quadrant & 2u;
  const bool negate_cos = ((quadrant ^ (quadrant >> 1)) & 1u) != 0;
  const std::int64_t sin_q31 = swap ? c : s;
  const std::int64_t cos_q31 = swap ? s : c;
  return {Fixed<Out>{detail::rescale(negate_sin ? -sin_q31 : sin_q31, 31 - Out)},
          Fixed<Out>{detail::rescale(negate_cos ? -cos_q31 : cos_q31, 31 - Out)}};
}

template <int F, std::int32_t L, std::int32_t H>
struct ScalarOps<Fixed<F, L, H>> {
  using T = Fixed<F, L, H>;
  // sin and cos lie in [-1, 1]; from_raw keeps a bounded Out's interval all the same.
  template <class Out>
  static constexpr SinCos<Out> sin_cos(T a) {
    const SinCos<Fixed<Out::fraction_bits>> sc = num::sin_cos<Out::fraction_bits>(a);
    return {Out::from_raw(sc.sin.raw), Out::from_raw(sc.cos.raw)};
  }
  static constexpr T half(T x) { return T{detail::rescale(x.raw, 1)}; }  // |x / 2| <= |x|: stays in [L, H]
  static constexpr T shift_down(T x, int n) { return T{detail::rescale(x.raw, n)}; }
  static constexpr T select(bool c, T a, T b) { return c ? a : b; }
  static constexpr int sign(T x) { return (x.raw > 0) - (x.raw < 0); }
  static constexpr T zero() { return T{0}; }
  static constexpr T one() {
    static_assert(F <= 30 && (std::int32_t{1} << F) <= H, "one(): the format cannot hold 1");
    return T{std::int32_t{1} << F};
  }
  static constexpr T div(T a, T b) { return T::from_raw(num::div<F>(a, b).raw); }
};

template <int F, std::int32_t L, std::int32_t H>
struct Constant<Fixed<F, L, H>> {
  static consteval Fixed<F, L, H> make(double v) { return fixed_constant<F, L, H>(v); }
};

template <int Out, std::int32_t LO, std::int32_t HO, class A, class B>
struct Divide<Fixed<Out, LO, HO>, A, B> {
  static constexpr Fixed<Out, LO, HO> apply(A a, B b) { return Fixed<Out, LO, HO>::from_raw(num::div<Out>(a, b).raw); }
};

template <int Out, std::int32_t LO, std::int32_t HO, class In>
struct SquareRoot<Fixed<Out, LO, HO>, In> {
  static constexpr Fixed<Out, LO, HO> apply(In x) { return Fixed<Out, LO, HO>::from_raw(num::sqrt<Out>(x).raw); }
};

}  // namespace cograsp::num
