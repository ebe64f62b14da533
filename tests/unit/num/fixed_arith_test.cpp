// Fixed-point add, subtract, multiply and narrowing: exact rounding bounds over large random sets
// (checked in 128-bit integers, not in floating point) and saturation exactly at the limits.
#include <gtest/gtest.h>

#include <random>

#include "firmware/num/fixed.hpp"
#include "firmware/num/fixed_host.hpp"

namespace cograsp::num {
namespace {

__extension__ typedef __int128 i128;  // exact reference arithmetic (GCC extension)

template <int F>
Fixed<F> random_fixed(std::mt19937_64& rng) {
  // Mix full-range values with small ones so that both ends of the range are exercised.
  const std::uint64_t r = rng();
  const int bits = 1 + static_cast<int>(r % 32);
  const std::int64_t v = static_cast<std::int64_t>(rng()) >> (64 - bits);
  return Fixed<F>{static_cast<std::int32_t>(v)};
}

// |narrow<G>(a * b) - a b| <= 0.5 LSB of G whenever the exact value is inside G's range.
template <int A, int B, int G>
void check_product(int samples) {
  std::mt19937_64 rng(A * 1000 + B * 10 + G);
  constexpr int s = A + B - G;
  int checked = 0;
  for (int i = 0; i < samples; ++i) {
    const Fixed<A> a = random_fixed<A>(rng);
    const Fixed<B> b = random_fixed<B>(rng);
    const Fixed<G> p = narrow<Fixed<G>>(a * b);
    const i128 exact = i128{a.raw} * b.raw;  // in units of 2^-(A+B)
    const i128 scaled = s >= 0 ? i128{p.raw} << s : i128{p.raw};
    const i128 target = s >= 0 ? exact : exact << -s;
    const i128 lsb = s >= 0 ? i128{1} << s : 1;
    const bool in_range = target >= (i128{INT32_MIN} * lsb) && target <= (i128{INT32_MAX} * lsb);
    if (in_range) {
      const i128 err2 = 2 * (scaled - target);
      ASSERT_LE(err2 < 0 ? -err2 : err2, lsb) << a.raw << " * " << b.raw;
      ++checked;
    } else {
      ASSERT_EQ(p.raw, target > 0 ? INT32_MAX : INT32_MIN) << "must saturate: " << a.raw << " * " << b.raw;
    }
  }
  EXPECT_GT(checked, samples / 4);
}

TEST(FixedArithmetic, ProductRoundsToHalfLsb) {
  check_product<30, 30, 30>(2'000'000);
  check_product<30, 28, 28>(2'000'000);
  check_product<24, 24, 20>(2'000'000);
  check_product<18, 28, 17>(2'000'000);
  check_product<24, 17, 16>(2'000'000);
  check_product<10, 10, 24>(1'000'000);  // widening: exact, saturating
}

TEST(FixedArithmetic, SumsSaturateExactlyAtTheLimits) {
  using F = Fixed<20>;
  EXPECT_EQ((F::max() + F{1}).raw, INT32_MAX);
  EXPECT_EQ((F::max() + F::max()).raw, INT32_MAX);
  EXPECT_EQ((F::min() - F{1}).raw, INT32_MIN);
  EXPECT_EQ((F::min() + F::min()).raw, INT32_MIN);
  EXPECT_EQ((F::max() + F{0}).raw, INT32_MAX);  // the limit itself is a value, not saturation
  EXPECT_EQ((F{INT32_MAX - 1} + F{1}).raw, INT32_MAX);
  EXPECT_EQ((-F::min()).raw, INT32_MAX);
  EXPECT_EQ((-F::max()).raw, -INT32_MAX);
  EXPECT_EQ((F{5} - F{7}).raw, -2);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1'000'000; ++i) {
    const F a = random_fixed<20>(rng), b = random_fixed<20>(rng);
    const std::int64_t s = std::int64_t{a.raw} + b.raw, d = std::int64_t{a.raw} - b.raw;
    ASSERT_EQ((a + b).raw, std::clamp<std::int64_t>(s, INT32_MIN, INT32_MAX));
    ASSERT_EQ((a - b).raw, std::clamp<std::int64_t>(d, INT32_MIN, INT32_MAX));
  }
}

TEST(FixedArithmetic, NarrowingSaturatesExactlyAtTheLimits) {
  // 2^31 - 1 LSB of Q.20 is the largest value; one half LSB more rounds up and saturates.
  const Wide<40> largest{std::int64_t{INT32_MAX} << 20};
  EXPECT_EQ(narrow<Fixed<20>>(largest).raw, INT32_MAX);
  const Wide<40> just_below_half{(std::int64_t{INT32_MAX} << 20) + (1 << 19) - 1};
  EXPECT_EQ(narrow<Fixed<20>>(just_below_half).raw, INT32_MAX);
  EXPECT_EQ(narrow<Fixed<20>>(Wide<40>{INT64_MAX}).raw, INT32_MAX);
  EXPECT_EQ(narrow<Fixed<20>>(Wide<40>{INT64_MIN}).raw, INT32_MIN);
  const Wide<40> smallest{std::int64_t{INT32_MIN} << 20};
  EXPECT_EQ(narrow<Fixed<20>>(smallest).raw, INT32_MIN);
  EXPECT_EQ(narrow<Fixed<20>>(Wide<40>{smallest.raw - (1 << 19) - 1}).raw, INT32_MIN);
  // Widening a format saturates instead of shifting bits out.
  EXPECT_EQ(narrow<Fixed<28>>(Fixed<20>{INT32_MAX}).raw, INT32_MAX);
  EXPECT_EQ(narrow<Fixed<28>>(Fixed<20>{-1}).raw, -256);
  EXPECT_EQ(narrow<Fixed<28>>(Fixed<20>{INT32_MIN}).raw, INT32_MIN);
  // Ties round toward +inf: +2.5 LSB -> 3, -2.5 LSB -> -2.
  EXPECT_EQ(narrow<Fixed<0>>(Wide<1>{5}).raw, 3);
  EXPECT_EQ(narrow<Fixed<0>>(Wide<1>{-5}).raw, -2);
}

TEST(FixedArithmetic, WideSumsSaturateInsteadOfWrapping) {
  EXPECT_EQ((Wide<40>{INT64_MAX} + Wide<40>{1}).raw, INT64_MAX);
  EXPECT_EQ((Wide<40>{INT64_MIN} - Wide<40>{1}).raw, INT64_MIN);
  EXPECT_EQ((-Wide<40>{INT64_MIN}).raw, INT64_MAX);
}

TEST(FixedArithmetic, CompileTimeConstantsAndHostConversions) {
  constexpr Fixed<30> half = fixed_constant<30>(0.5);
  static_assert(half.raw == (1 << 29));
  constexpr Fixed<16> g = fixed_constant<16>(-9.81);
  static_assert(g.raw == -642908);  // round(-9.81 * 65536)
  EXPECT_DOUBLE_EQ(to_double(g), -642908.0 / 65536.0);
  EXPECT_EQ(to_fixed<20>(1e9).raw, INT32_MAX);
  EXPECT_EQ(to_fixed<20>(-1e9).raw, INT32_MIN);
  EXPECT_EQ(to_fixed<20>(std::nan("")).raw, 0);
}

}  // namespace
}  // namespace cograsp::num
