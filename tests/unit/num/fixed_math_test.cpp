// Division, square root and sin/cos in fixed point: error bounds measured over large random sets
// (division and sqrt checked exactly in 128-bit integers, sin/cos against long double).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "firmware/num/fixed_host.hpp"
#include "firmware/num/fixed_math.hpp"

namespace cograsp::num {
namespace {

__extension__ typedef __int128 i128;  // exact reference arithmetic (GCC extension)
__extension__ typedef unsigned __int128 u128;

std::int32_t random_raw(std::mt19937_64& rng) {
  const int bits = 1 + static_cast<int>(rng() % 32);
  return static_cast<std::int32_t>(static_cast<std::int64_t>(rng()) >> (64 - bits));
}

// |div<Out>(a, b) - a/b| <= 0.5 LSB where a/b is inside Out's range; saturation outside.
template <int Out, int A, int B>
void check_division(int samples) {
  std::mt19937_64 rng(Out * 100 + A * 10 + B);
  constexpr int k = Out - A + B;
  for (int i = 0; i < samples; ++i) {
    const Fixed<A> a{random_raw(rng)};
    const Fixed<B> b{random_raw(rng)};
    const Fixed<Out> q = div<Out>(a, b);
    const i128 n = i128{a.raw} << k;  // a/b = n / b.raw in units of 2^-Out
    if (b.raw == 0) {
      ASSERT_EQ(q.raw, a.raw > 0 ? INT32_MAX : (a.raw < 0 ? INT32_MIN : 0));
      continue;
    }
    const i128 d = b.raw;
    // exact quotient inside the range?  INT32_MIN - 0.5 < n/d < INT32_MAX + 0.5
    const i128 lo = (2 * i128{INT32_MIN} - 1) * (d < 0 ? -d : d), hi = (2 * i128{INT32_MAX} + 1) * (d < 0 ? -d : d);
    const i128 n2 = 2 * (d < 0 ? -n : n);  // 2 n sign-adjusted so that the divisor is positive
    if (n2 > lo && n2 < hi) {
      const i128 err2 = 2 * (i128{q.raw} * d - n);  // 2 (q - n/d) d
      const i128 ad = d < 0 ? -d : d;
      ASSERT_LE(err2 < 0 ? -err2 : err2, ad) << a.raw << " / " << b.raw << " -> " << q.raw;
    } else {
      ASSERT_EQ(q.raw, n2 > 0 ? INT32_MAX : INT32_MIN) << a.raw << " / " << b.raw;
    }
  }
}

// The long division against the exact quotient in 128 bits: round(n / d) with ties up, the clamp
// at 2^32 and above, over random operands of every size and the edges of its normalisation.
TEST(FixedMath, DividesExactlyLikeTheDefinition) {
  auto expected = [](std::uint64_t n, std::uint64_t d) -> std::uint64_t {
    if (n == 0) return 0;
    if (d == 0 || (n >> 32) >= d) return 0xFFFFFFFFu;
    return static_cast<std::uint64_t>((2 * u128{n} + d) / (2 * u128{d}));
  };
  std::mt19937_64 rng(64);
  std::vector<std::uint64_t> divisors = {1,      2,      3,          0xFFFF,     0x10000,    0x10001,
                                         0x7FFF, 0x8000, 0x7FFFFFFF, 0x40000000, 0x3FFFFFFF, 0x12345678};
  for (int i = 0; i < 200; ++i) divisors.push_back((rng() >> (33 + rng() % 31)) | 1);
  for (std::uint64_t d : divisors) {
    const std::uint64_t edges[] = {
        0, 1, d - 1, d, d + 1, (d << 32) - 1, (d << 32), (d << 32) - d, (d << 31) + d / 2, 0x7FFFFFFFFFFFFFFFull};
    for (std::uint64_t n : edges) ASSERT_EQ(detail::divide_rounded(n, d), expected(n, d)) << n << " / " << d;
  }
  for (int i = 0; i < 5'000'000; ++i) {
    const std::uint64_t d = rng() >> (33 + rng() % 31);  // 0 .. 2^31 - 1
    const std::uint64_t n = rng() >> (1 + rng() % 63);   // < 2^63
    ASSERT_EQ(detail::divide_rounded(n, d), expected(n, d)) << n << " / " << d;
  }
}

TEST(FixedMath, DivisionRoundsToHalfLsb) {
  check_division<24, 24, 24>(2'000'000);
  check_division<30, 30, 30>(2'000'000);
  check_division<20, 24, 20>(2'000'000);
  check_division<16, 20, 28>(2'000'000);
  check_division<30, 0, 0>(500'000);
  EXPECT_EQ(div<24>(Fixed<24>{INT32_MIN}, Fixed<24>{INT32_MIN}).raw, 1 << 24);
  EXPECT_EQ(div<24>(Fixed<24>{INT32_MIN}, Fixed<24>{1 << 24}).raw, INT32_MIN);  // exactly the limit
  EXPECT_EQ(div<24>(Fixed<24>{0}, Fixed<24>{0}).raw, 0);
}

template <int Out, int F>
void check_sqrt(int samples) {
  std::mt19937_64 rng(Out * 100 + F);
  constexpr int k = 2 * Out - F;
  for (int i = 0; i < samples; ++i) {
    const Fixed<F> x{random_raw(rng)};
    const Fixed<Out> r = sqrt<Out>(x);
    if (x.raw <= 0) {
      ASSERT_EQ(r.raw, 0);
      continue;
    }
    // round(sqrt(n)) = r  <=>  (2r - 1)^2 <= 4n <= (2r + 1)^2 (the bound is the 0.5 LSB of rounding).
    const i128 n4 = (i128{x.raw} << k) * 4;
    const i128 max_lo = (2 * i128{INT32_MAX} + 1) * (2 * i128{INT32_MAX} + 1);
    if (n4 >= max_lo) {  // sqrt beyond Out's range: saturates exactly at its largest value
      ASSERT_EQ(r.raw, INT32_MAX);
      continue;
    }
    const i128 lo = (2 * i128{r.raw} - 1) * (2 * i128{r.raw} - 1), hi = (2 * i128{r.raw} + 1) * (2 * i128{r.raw} + 1);
    ASSERT_TRUE(lo <= n4 && n4 <= hi) << "sqrt(" << x.raw << ") -> " << r.raw;
  }
}

TEST(FixedMath, SquareRootRoundsToHalfLsb) {
  check_sqrt<24, 24>(2'000'000);
  check_sqrt<28, 24>(2'000'000);
  check_sqrt<16, 0>(1'000'000);
  check_sqrt<30, 28>(1'000'000);
  EXPECT_EQ(sqrt<15>(Fixed<30>{1 << 30}).raw, 1 << 15);  // sqrt(1) exactly
}

// Largest error of sin and cos in LSB of Out over the angles a(i), compared with long double.
template <int Out, int F, class Angles>
double worst_trig_error_lsb(long count, Angles angle) {
  double worst = 0;
  for (long i = 0; i < count; ++i) {
    const Fixed<F> a = angle(i);
    const auto sc = sin_cos<Out>(a);
    const long double x = std::ldexp(static_cast<long double>(a.raw), -F);
    const long double lsb = std::ldexp(1.0L, -Out);
    const double es =
        static_cast<double>(std::fabs(std::ldexp(static_cast<long double>(sc.sin.raw), -Out) - sinl(x)) / lsb);
    const double ec =
        static_cast<double>(std::fabs(std::ldexp(static_cast<long double>(sc.cos.raw), -Out) - cosl(x)) / lsb);
    worst = std::max({worst, es, ec});
  }
  return worst;
}

TEST(FixedMath, SinCosWithinOneAndAHalfLsbOfQ30OverTheWholeAngleRange) {
  // Angles in Q6.25 (the controller's format), uniformly over all 2^32 raw values.
  std::mt19937_64 rng(17);
  const double random_worst =
      worst_trig_error_lsb<30, 25>(4'000'000, [&](long) { return Fixed<25>{static_cast<std::int32_t>(rng())}; });
  // Around every multiple of pi/4 up to ±64 rad, where quadrants and polynomial ranges meet.
  const double boundary_worst = worst_trig_error_lsb<30, 25>(163 * 2001, [](long i) {
    const long k = i / 2001 - 81, d = i % 2001 - 1000;
    return Fixed<25>{static_cast<std::int32_t>(std::llround(std::ldexp(k * M_PI / 4, 25)) + d)};
  });
  // Exhaustively on [-1/8, 1/8] rad: every raw value there.
  const double dense_worst = worst_trig_error_lsb<30, 25>(
      2 * (1 << 22) + 1, [](long i) { return Fixed<25>{static_cast<std::int32_t>(i - (1 << 22))}; });
  RecordProperty("sin_cos_worst_lsb_random", std::to_string(random_worst));
  RecordProperty("sin_cos_worst_lsb_boundaries", std::to_string(boundary_worst));
  RecordProperty("sin_cos_worst_lsb_dense", std::to_string(dense_worst));
  std::printf("sin/cos Q30 worst error [LSB]: random %.3f, quadrant boundaries %.3f, dense [-1/8,1/8] %.3f\n",
              random_worst, boundary_worst, dense_worst);
  // The bound is 4 LSB at >= 28 fraction bits; this implementation stays below 1.4 (the phase constant and
  // Q1.31 Horner rounding).
  EXPECT_LE(random_worst, 1.5);
  EXPECT_LE(boundary_worst, 1.5);
  EXPECT_LE(dense_worst, 1.5);
}

TEST(FixedMath, SinCosOfOtherAngleFormats) {
  std::mt19937_64 rng(23);
  EXPECT_LE(
      (worst_trig_error_lsb<30, 29>(2'000'000, [&](long) { return Fixed<29>{static_cast<std::int32_t>(rng())}; })),
      1.5);
  EXPECT_LE(
      (worst_trig_error_lsb<28, 20>(2'000'000, [&](long) { return Fixed<20>{static_cast<std::int32_t>(rng())}; })),
      1.0);
  EXPECT_EQ(sin_cos<30>(Fixed<25>{0}).cos.raw, 1 << 30);
  EXPECT_EQ(sin_cos<30>(Fixed<25>{0}).sin.raw, 0);
}

}  // namespace
}  // namespace cograsp::num
