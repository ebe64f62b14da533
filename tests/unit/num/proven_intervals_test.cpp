// The intervals that fixed-point types carry (fixed.hpp): what the types claim, and that the plain
// additions they allow give exactly what exact arithmetic, rounded and saturated, gives, at the
// extremes of every operand (checked in 128-bit integers).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <type_traits>

#include "firmware/model/fixed_quantities.hpp"
#include "firmware/num/fixed.hpp"
#include "firmware/num/mat3.hpp"

namespace cograsp::num {
namespace {

__extension__ typedef __int128 i128;

using Full = Fixed<24>;
using Unit = model::FixedQuantities::Real;  // ±1.25 in Q30
constexpr std::int32_t unit_max = Unit::raw_max;

// What a product's, a difference's and a sum's types claim.
using P = decltype(Full{} * Full{});
static_assert(P::lo == std::int64_t{INT32_MIN} * INT32_MAX && P::hi == std::int64_t{INT32_MIN} * INT32_MIN);
// a cross product's component: a difference of two full-range products stays inside 64 bits
using CrossTerm = decltype(Full{} * Full{} - Full{} * Full{});
static_assert(CrossTerm::lo > INT64_MIN && CrossTerm::hi < INT64_MAX);
// a sum of two full-range products does not (INT32_MIN^2 twice is 2^63): saturating, full interval
using TwoProducts = decltype(Full{} * Full{} + Full{} * Full{});
static_assert(TwoProducts::lo == INT64_MIN && TwoProducts::hi == INT64_MAX);
// a rotation row times a vector: three products with a ±1.25 factor stay inside 64 bits
using RotationRow = decltype(Unit{} * Full{} + Unit{} * Full{} + Unit{} * Full{});
static_assert(RotationRow::hi == 3 * std::int64_t{unit_max} * 2147483648LL && RotationRow::lo == -RotationRow::hi);
static_assert(std::is_same_v<decltype(Mat3<Unit>{} * Vec3<Full>{}), Vec3<RotationRow>>);
// four such products would not: the type falls back to the saturating full interval
using FourTerms = decltype(RotationRow{} + Unit{} * Full{});
static_assert(FourTerms::lo == INT64_MIN && FourTerms::hi == INT64_MAX);

std::int32_t random_raw(std::mt19937_64& rng, std::int32_t lo, std::int32_t hi) {
  // A third each: an extreme, a value near an extreme, anything in the interval.
  const std::uint64_t r = rng();
  switch (r % 3) {
    case 0:
      return (r >> 8) & 1 ? hi : lo;
    case 1:
      return (r >> 8) & 1 ? hi - static_cast<std::int32_t>((r >> 9) % 64)
                          : lo + static_cast<std::int32_t>((r >> 9) % 64);
    default:
      return static_cast<std::int32_t>(std::uniform_int_distribution<std::int64_t>(lo, hi)(rng));
  }
}

// exact / 2^s rounded to nearest (ties up), saturated to 32 bits, clamped to [lo, hi].
std::int32_t reference(i128 exact, int s, std::int32_t lo, std::int32_t hi) {
  const i128 q = (exact + (i128{1} << (s - 1))) >> s;
  const i128 sat = std::clamp<i128>(q, INT32_MIN, INT32_MAX);
  return static_cast<std::int32_t>(std::clamp<i128>(sat, lo, hi));
}

TEST(ProvenIntervals, CrossProductTermsAreExactAtTheExtremes) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 1'000'000; ++i) {
    const Full a{random_raw(rng, INT32_MIN, INT32_MAX)}, b{random_raw(rng, INT32_MIN, INT32_MAX)};
    const Full c{random_raw(rng, INT32_MIN, INT32_MAX)}, d{random_raw(rng, INT32_MIN, INT32_MAX)};
    const i128 exact = i128{a.raw} * b.raw - i128{c.raw} * d.raw;
    ASSERT_EQ(narrow<Fixed<20>>(a * b - c * d).raw, reference(exact, 28, INT32_MIN, INT32_MAX));
    ASSERT_EQ(narrow<Fixed<40 - 31>>(a * b - c * d).raw, reference(exact, 39, INT32_MIN, INT32_MAX));
    ASSERT_EQ(narrow<Unit>(a * b - c * d).raw, reference(exact, 18, -unit_max, unit_max));
  }
}

TEST(ProvenIntervals, RotationRowsAreExactAtTheExtremes) {
  std::mt19937_64 rng(12);
  for (int i = 0; i < 1'000'000; ++i) {
    Mat3<Unit> R{};
    Vec3<Full> v{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R.m[r][c] = Unit{random_raw(rng, -unit_max, unit_max)};
      v[r] = Full{random_raw(rng, INT32_MIN, INT32_MAX)};
    }
    const Vec3<Full> w = narrow_v<Full>(R * v);
    const Mat3<Unit> RR = mul<Unit>(R, R);
    for (int r = 0; r < 3; ++r) {
      const i128 exact = i128{R.m[r][0].raw} * v.x.raw + i128{R.m[r][1].raw} * v.y.raw + i128{R.m[r][2].raw} * v.z.raw;
      ASSERT_EQ(w[r].raw, reference(exact, 30, INT32_MIN, INT32_MAX));
      const i128 rr = i128{R.m[r][0].raw} * R.m[0][1].raw + i128{R.m[r][1].raw} * R.m[1][1].raw +
                      i128{R.m[r][2].raw} * R.m[2][1].raw;
      ASSERT_EQ(RR.m[r][1].raw, reference(rr, 30, -unit_max, unit_max));
    }
  }
}

TEST(ProvenIntervals, SumsThatCouldLeave64BitsStillSaturate) {
  const Full m{INT32_MIN};
  // six times INT32_MIN^2 = 1.5 2^64: the saturating path, the largest value, not a wrapped one
  const auto six = sum_of<6>([&](int) { return m * m; });
  static_assert(decltype(six)::hi == INT64_MAX);
  EXPECT_EQ(six.raw, INT64_MAX);
  EXPECT_EQ(narrow<Full>(six).raw, INT32_MAX);
  EXPECT_EQ(narrow<Full>(m * m + m * m).raw, INT32_MAX);
  const Full M{INT32_MAX};
  EXPECT_EQ(narrow<Full>(sum_of<4>([&](int) { return m * M; })).raw, INT32_MIN);
}

TEST(ProvenIntervals, BoundedFormatsStayInTheirInterval) {
  EXPECT_EQ(Unit::from_raw(INT32_MAX).raw, unit_max);
  EXPECT_EQ(Unit::from_raw(INT32_MIN).raw, -unit_max);
  EXPECT_EQ(Unit::from_raw(12345).raw, 12345);
  EXPECT_EQ(one<Unit>().raw, 1 << 30);
  std::mt19937_64 rng(13);
  for (int i = 0; i < 1'000'000; ++i) {
    const Unit a{random_raw(rng, -unit_max, unit_max)}, b{random_raw(rng, -unit_max, unit_max)};
    ASSERT_EQ((a + b).raw, std::clamp<std::int64_t>(std::int64_t{a.raw} + b.raw, -unit_max, unit_max));
    ASSERT_EQ((a - b).raw, std::clamp<std::int64_t>(std::int64_t{a.raw} - b.raw, -unit_max, unit_max));
    ASSERT_EQ((-a).raw, -a.raw);
    ASSERT_EQ(narrow<Unit>(a * b).raw, reference(i128{a.raw} * b.raw, 30, -unit_max, unit_max));
    const Full f{random_raw(rng, INT32_MIN, INT32_MAX)};
    ASSERT_EQ(narrow<Unit>(f).raw, reference(i128{f.raw} << 20, 14, -unit_max, unit_max));  // Q24 -> Q30
  }
}

}  // namespace
}  // namespace cograsp::num
