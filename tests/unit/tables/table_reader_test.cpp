// The table's firmware half against tables that are wrong in every way the format allows: every
// single-byte corruption, every truncation, and each semantic check on its own (with a valid CRC).
#include <gtest/gtest.h>

#include <algorithm>

#include "firmware/num/fixed_host.hpp"
#include "tables/compiler/table_builder.hpp"
#include "tables/format/crc32.hpp"
#include "tables/reader/table_interpolator.hpp"
#include "tests/support/synthetic_plan.hpp"

namespace cograsp::tables {
namespace {

constexpr std::uint64_t kModel = 0x0123456789ABCDEFull;

struct SmallTable {
  PlanSignals signals;
  TableLayout layout;
  std::vector<std::uint8_t> bytes;
  TableExpectation expected;
};

// 256 samples: whole knot intervals at every spacing up to 64.
SmallTable small_table_with(int robots, bool contact, const TableLayout& layout) {
  SmallTable t;
  t.signals = test::synthetic_signals(robots, contact, 0.1024);
  t.layout = layout;
  t.signals.extend_at_rest(std::size_t{t.layout.knots.back()} + 1);
  t.bytes = build_table(t.signals, t.layout, {kModel, 42});
  t.expected = {robots, contact, 400, kModel};
  return t;
}

SmallTable small_table(int robots = 1, bool contact = false, std::uint32_t spacing = 64, int extra = 0) {
  return small_table_with(robots, contact, uniform_layout(257, spacing, extra));
}

using test::irregular_layout;

TableError open(const std::vector<std::uint8_t>& b, const TableExpectation& e) {
  TableView v;
  return v.open(b.data(), b.size(), e);
}

// Re-seals a table after an edit so that only the semantic checks can catch it.
void reseal(std::vector<std::uint8_t>& b) {
  const std::uint32_t crc = crc32(b.data(), b.size() - 4);
  for (int i = 0; i < 4; ++i) b[b.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
}

TEST(TableReader, AcceptsWhatTheBuilderWrites) {
  for (const bool contact : {false, true})
    for (const int robots : {1, 2}) {
      const SmallTable t = small_table(robots, contact);
      EXPECT_EQ(open(t.bytes, t.expected), TableError::ok) << robots << " robots, contact " << contact;
      EXPECT_EQ(t.bytes.size(), table_size(robots, contact, t.layout.knots.size(), t.layout.extra_orders));
    }
}

TEST(TableReader, RejectsEverySingleByteCorruption) {
  const SmallTable t = small_table();
  ASSERT_LT(t.bytes.size(), 2000u);
  std::vector<std::uint8_t> b = t.bytes;
  long accepted = 0, tried = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const std::uint8_t original = b[i];
    for (int v = 0; v < 256; ++v) {
      if (v == original) continue;
      b[i] = static_cast<std::uint8_t>(v);
      ++tried;
      accepted += open(b, t.expected) == TableError::ok;
    }
    b[i] = original;
  }
  EXPECT_EQ(accepted, 0) << "of " << tried << " corrupted tables";
  EXPECT_EQ(tried, 255 * static_cast<long>(b.size()));
}

TEST(TableReader, RejectsEveryTruncationAndTrailingBytes) {
  const SmallTable t = small_table();
  for (std::size_t n = 0; n < t.bytes.size(); ++n) {
    const std::vector<std::uint8_t> prefix(t.bytes.begin(), t.bytes.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE(open(prefix, t.expected), TableError::ok) << n << " bytes";
  }
  std::vector<std::uint8_t> longer = t.bytes;
  longer.push_back(0);
  EXPECT_EQ(open(longer, t.expected), TableError::size_mismatch);
  EXPECT_EQ(open({}, t.expected), TableError::too_short);
}

TEST(TableReader, RefusesTablesForOtherRobotsPeriodsOrSignalSets) {
  const SmallTable t = small_table(2, true);
  TableExpectation e = t.expected;
  e.model_hash ^= 1;
  EXPECT_EQ(open(t.bytes, e), TableError::model_mismatch);
  e = t.expected, e.period_us = 500;
  EXPECT_EQ(open(t.bytes, e), TableError::wrong_period);
  e = t.expected, e.robots = 1;
  EXPECT_EQ(open(t.bytes, e), TableError::bad_robot_count);
  e = t.expected, e.contact = false;
  EXPECT_EQ(open(t.bytes, e), TableError::bad_flags);
}

// Each semantic check on its own: the field changed, the CRC recomputed.
TEST(TableReader, EachCheckCatchesItsOwnField) {
  const SmallTable t = small_table(2, true);
  struct Case {
    const char* what;
    std::size_t at;
    std::uint8_t value;
    TableError expected;
  };
  const std::uint32_t payload = load_u32(t.bytes.data() + offset::payload_offset);
  const std::uint32_t stride = load_u32(t.bytes.data() + offset::knot_stride);
  const Case cases[] = {
      {"magic", offset::magic, 'X', TableError::bad_magic},
      {"version", offset::version, kVersion + 1, TableError::bad_version},
      {"header size", offset::header_size, 65, TableError::bad_header_size},
      {"robots", offset::robots, 3, TableError::bad_robot_count},
      {"joints", offset::joints, 7, TableError::bad_joint_count},
      {"signal count", offset::signal_count, 9, TableError::signal_mismatch},
      {"extra orders", offset::extra_orders, 2, TableError::bad_extra_orders},
      {"period", offset::period_us + 3, 0x80, TableError::wrong_period},
      {"largest gap", offset::largest_gap, 65, TableError::bad_largest_gap},
      {"knot count", offset::knot_count, 1, TableError::bad_knot_count},
      {"sample count", offset::sample_count, 7, TableError::bad_sample_count},
      {"payload offset", offset::payload_offset, 1, TableError::bad_payload_layout},
      {"knot stride", offset::knot_stride, 0, TableError::bad_payload_layout},
      {"flags", offset::flags + 1, 1, TableError::bad_flags},
      {"signal kind", kHeaderSize + 0, 2, TableError::signal_mismatch},
      {"signal robot", kHeaderSize + kDirectoryEntrySize * kSignalsPerRobot + 1, 0, TableError::signal_mismatch},
      {"Q format", kHeaderSize + 8, 24, TableError::signal_mismatch},
      {"knot index", payload + stride, 7, TableError::knot_not_monotonic},
      // Joint velocity of robot 1, joint 1, at the first knot: order 1 follows 6 positions.
      {"first knot moves", payload + kKnotIndexSize + 4 * 6 + 1, 1, TableError::not_at_rest},
  };
  for (const Case& c : cases) {
    std::vector<std::uint8_t> b = t.bytes;
    b[c.at] = c.value;
    reseal(b);
    EXPECT_EQ(open(b, t.expected), c.expected) << c.what << ": " << describe(open(b, t.expected));
  }
}

// Knots may sit any 1..64 samples apart; the header names the largest gap, which must be there, and
// the last knot is the last sample.
TEST(TableReader, KnotsSitAtAnyGapUpToTheLargest) {
  const SmallTable t = small_table_with(2, true, irregular_layout(1));
  ASSERT_EQ(open(t.bytes, t.expected), TableError::ok);
  TableHeader h;
  ASSERT_EQ(parse_table(t.bytes.data(), t.bytes.size(), h), TableError::ok);
  EXPECT_EQ(h.largest_gap, 64u);
  EXPECT_EQ(h.knot_count, 12u);
  EXPECT_EQ(h.sample_count, 257u);
  const std::uint32_t payload = load_u32(t.bytes.data() + offset::payload_offset);
  const std::uint32_t stride = load_u32(t.bytes.data() + offset::knot_stride);
  const auto knot_at = [&](std::uint32_t k) { return payload + k * stride; };
  struct Case {
    const char* what;
    std::size_t at;
    std::uint32_t value;
    TableError expected;
  };
  const Case cases[] = {
      {"first knot not at sample 0", knot_at(0), 1, TableError::knot_not_monotonic},
      {"two knots at one sample", knot_at(1), 0, TableError::knot_not_monotonic},
      {"knots out of order", knot_at(2), 0, TableError::knot_not_monotonic},
      {"a gap beyond the largest", offset::largest_gap, 63, TableError::knot_not_monotonic},
      {"the largest gap not among them", knot_at(2), 64, TableError::knot_not_monotonic},
      {"the last knot short of the last sample", offset::sample_count, 258, TableError::bad_sample_count},
  };
  for (const Case& c : cases) {
    std::vector<std::uint8_t> b = t.bytes;
    for (int i = 0; i < 4; ++i) b[c.at + i] = static_cast<std::uint8_t>(c.value >> (8 * i));
    reseal(b);
    EXPECT_EQ(open(b, t.expected), c.expected) << c.what << ": " << describe(open(b, t.expected));
  }
}

TEST(TableReader, EveryErrorHasAReason) {
  for (int e = 0; e <= static_cast<int>(TableError::deflection_out_of_range); ++e)
    EXPECT_STRNE(describe(static_cast<TableError>(e)), "unknown error") << e;
}

// Between knots every output stays within the Hermite remainder bound plus rounding:
// |f^(k) - p_k| <= max|f^(k+2n)| (h/2)^(2n) / (2n)! with n orders k..K-1; a degree-7 motion's
// positions are exact with one extra order (septic Hermite) up to the formats' rounding.
TEST(TableInterpolation, ReproducesPolynomialsAndKeepsTheHermiteBound) {
  for (const int extra : {0, 1}) {
    const SmallTable t = small_table(1, false, 16, extra);
    TableView v;
    ASSERT_EQ(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
    const TableInterpolator interp(v);
    const double T = (t.signals.plan_samples - 1) * 400e-6, h = 16 * 400e-6;
    double worst_q = 0, worst_dq = 0, worst_ddq = 0;
    RobotReference ref{};
    for (std::uint32_t i = 0; i < v.header().sample_count; ++i) {
      interp.at_with_joints(i, &ref);
      for (int j = 0; j < 6; ++j) {
        const auto& x = t.signals.samples[i][0][0];
        worst_q = std::max(worst_q, std::abs(num::to_double(ref.q[j]) - x[0][j]));
        worst_dq = std::max(worst_dq, std::abs(num::to_double(ref.dq[j]) - x[1][j]));
        worst_ddq = std::max(worst_ddq, std::abs(num::to_double(ref.ddq[j]) - x[2][j]));
      }
    }
    // Rounding: a few LSB of each format (Q6.25, Q7.24, Q13.18).
    double bound[3] = {8 * std::ldexp(1, -25), 8 * std::ldexp(1, -24), 8 * std::ldexp(1, -18)};
    {
      // n = 3 + extra - k orders for output k: remainder with f^(k+2n) of A S(t/T), |A| <= 1 (zero
      // for k + 2n > 7: positions with one extra order are exact).
      auto max_derivative = [&](int k) {
        double m = 0;
        for (int i = 0; i <= 1000; ++i) m = std::max(m, std::abs(test::smoothstep7(i / 1000.0, k)));
        return 1.0 * m / std::pow(T, k);
      };
      auto remainder = [&](int k, int n) {
        if (k + 2 * n > 7) return 0.0;
        double f = 1;
        for (int i = 2; i <= 2 * n; ++i) f *= i;
        return max_derivative(k + 2 * n) * std::pow(h / 2, 2 * n) / f;
      };
      for (int k = 0; k < 3; ++k) bound[k] += remainder(k, 3 + extra - k);
    }
    EXPECT_LE(worst_q, bound[0]) << "extra " << extra;
    EXPECT_LE(worst_dq, bound[1]) << "extra " << extra;
    EXPECT_LE(worst_ddq, bound[2]) << "extra " << extra;
    if (extra == 0) {
      EXPECT_GT(worst_ddq, 100 * std::ldexp(1, -18)) << "the linear q'' should show its error";
    }
  }
}

// Output k of signal s, component c, of a reference, in double.
double output(const RobotReference& r, int s, int k, int c) {
  switch (s) {
    case 0:
      return k == 0 ? num::to_double(r.q[c]) : k == 1 ? num::to_double(r.dq[c]) : num::to_double(r.ddq[c]);
    case 1:
      return k == 0   ? num::to_double(r.position[c])
             : k == 1 ? num::to_double(r.velocity[c])
                      : num::to_double(r.acceleration[c]);
    case 2:
      return num::to_double(r.rotation.m[c / 3][c % 3]);
    case 3:
      return k == 0 ? num::to_double(r.angular_velocity[c]) : num::to_double(r.angular_acceleration[c]);
    case 4:
      return num::to_double(r.normal_force);
    case 5:
      return num::to_double(r.inverse_root_mass[c]);
    case 6:
      return num::to_double(r.inverse_root_inertia[c]);
    case 7:
      return num::to_double(r.penetration_offset);
    default:
      return k == 0 ? num::to_double(r.gear_deflection[c]) : num::to_double(r.gear_deflection_rate[c]);
  }
}

// Every signal the controller reads (joints, tool position, rotation, angular velocity, normal force,
// task inertia, penetration offset, gear deflection), both robots, at knot spacings 4 and 16 with and without the extra
// order: between knots each output stays within the Hermite remainder bound of its own n = stored orders - k plus the
// rounding of its format (a few LSB). The synthetic motion is x0 + A S(t/T) per component (the angular velocity its
// rate), so max|f^(m)| is max|A| max|S^(m)| / T^m, zero beyond degree 7.
TEST(TableInterpolation, EverySignalBetweenKnotsKeepsTheHermiteBound) {
  double max_S[9] = {};
  for (int m = 0; m <= 8; ++m)
    for (int i = 0; i <= 2000; ++i) max_S[m] = std::max(max_S[m], std::abs(test::smoothstep7(i / 2000.0, m)));
  for (const int spacing : {4, 16})
    for (const int extra : {0, 1}) {
      const SmallTable t = small_table(2, true, spacing, extra);
      TableView v;
      ASSERT_EQ(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
      const TableInterpolator interp(v);
      const double T = (t.signals.plan_samples - 1) * 400e-6, h = spacing * 400e-6;
      double worst_ratio[kSignalsPerRobot] = {};
      RobotReference ref[2];
      for (std::uint32_t i = 0; i < t.signals.plan_samples; ++i) {
        interp.at_with_joints(i, ref);
        for (int r = 0; r < 2; ++r)
          for (int s = 0; s < kSignalsPerRobot; ++s) {
            const SignalSpec& sp = kSignalSpecs[s];
            const int K = stored_orders(sp, extra), rate = s == 3 ? 1 : 0;
            for (int k = 0; k < sp.outputs; ++k)
              for (int c = 0; c < sp.components; ++c) {
                const double A = (s == 2 ? 0.3 : s >= 7 ? 0.01 : 1.0) * (0.5 + 0.1 * c + 0.05 * r);
                const int n = K - k, m = k + 2 * n + rate;  // the derivative of S in the remainder
                double f = 1;
                for (int q = 2; q <= 2 * n; ++q) f *= q;
                const double remainder = m > 7 ? 0.0 : A * max_S[m] / std::pow(T, m) * std::pow(h / 2, 2 * n) / f;
                const double bound = remainder + 8 * std::ldexp(1.0, -sp.frac_bits[k]);
                const double error = std::abs(output(ref[r], s, k, c) - t.signals.samples[i][r][s][k][c]);
                ASSERT_LE(error, bound) << "signal " << s << " order " << k << " component " << c << " robot " << r
                                        << " sample " << i << " spacing " << spacing << " extra " << extra;
                worst_ratio[s] = std::max(worst_ratio[s], error / bound);
              }
          }
      }
      // Not only rounding: at spacing 16 the linear paths (f_N; σ without its rate) show their
      // interpolation error.
      if (spacing == 16) {
        EXPECT_GT(worst_ratio[4], 0.2) << "normal force, extra " << extra;
        if (extra == 0) {
          EXPECT_GT(worst_ratio[5], 0.2) << "inverse root mass";
        }
      }
    }
}

// A knot at every sample (the paper plans' tables) reads the stored values; at a knot the Hermite
// path gives exactly the same, so both paths agree bit for bit where they meet.
// The reader's sums of products against the Hermite interpolant of the same stored values computed
// in double, at the largest knot interval (64 samples, where the weights of the derivative terms are
// largest) and at knots 1..64 samples apart in no order (the knot found by the reader's search, h
// and τ per gap): within a few LSB of every output plus the Q1.30 basis' own rounding times the
// value (2^-26 of it: 16 LSB for a rotation entry near 1, less than one for a position), so no weight
// is clamped at any allowed h.
TEST(TableInterpolation, AtEveryGapTheSumsAreTheHermiteOfTheStoredValues) {
  auto A = [](int n, int i, double t) {  // hermite_weights.hpp
    double sum = 0, binomial = 1, fact = 1;
    for (int k = 0; k <= n - 1 - i; ++k) {
      sum += binomial * std::pow(t, k);
      binomial = binomial * (n + k) / (k + 1);
    }
    for (int f = 2; f <= i; ++f) fact *= f;
    return std::pow(t, i) / fact * std::pow(1 - t, n) * sum;
  };
  for (const bool irregular : {false, true})
    for (const int extra : {0, 1}) {
      const SmallTable t =
          small_table_with(2, true, irregular ? irregular_layout(extra) : uniform_layout(257, 64, extra));
      TableView v;
      ASSERT_EQ(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
      const TableInterpolator interp(v);
      const std::vector<std::uint32_t>& knots = t.layout.knots;
      double worst = 0;  // of the allowed error
      for (std::uint32_t i = 0; i + 1 < v.header().sample_count; ++i) {
        RobotReference ref[2];
        interp.at_with_joints(i, ref);
        const auto knot =
            static_cast<std::uint32_t>(std::upper_bound(knots.begin(), knots.end(), i) - knots.begin() - 1);
        const double gap = knots[knot + 1] - knots[knot], h = gap * 400e-6, tau = (i - knots[knot]) / gap;
        for (int r = 0; r < 2; ++r)
          for (int s = 0; s < kSignalsPerRobot; ++s) {
            const SignalSpec& sp = kSignalSpecs[s];
            const int K = stored_orders(sp, extra);
            for (int c = 0; c < sp.components; ++c)
              for (int k = 0; k < sp.outputs; ++k) {
                double p = 0;
                for (int j = 0; j < K - k; ++j) {
                  auto value = [&](std::uint32_t at) {
                    return std::ldexp(v.raw(at, r, s, k + j, c), -sp.frac_bits[k + j]);
                  };
                  p += value(knot) * std::pow(h, j) * A(K - k, j, tau) +
                       value(knot + 1) * std::pow(-h, j) * A(K - k, j, 1 - tau);
                }
                const double lsb = std::ldexp(1.0, -sp.frac_bits[k]);
                const double allowed = 4 * lsb + std::ldexp(std::abs(p), -26);
                worst = std::max(worst, std::abs(output(ref[r], s, k, c) - p) / allowed);
              }
          }
      }
      EXPECT_LE(worst, 1.0) << "extra " << extra << " irregular " << irregular;
      EXPECT_GT(worst, 0.0) << "extra " << extra;  // rounding is there: the comparison is real
    }
}

// Stored values at the ends of their formats, alternating in sign, at the largest interval (the
// first and last knot at rest as the check requires): the sums stay inside 64 bits (the sanitizer build checks it) and
// the outputs saturate.
TEST(TableInterpolation, ExtremeStoredValuesSaturateWithoutOverflow) {
  for (const int extra : {0, 1}) {
    SmallTable t = small_table(2, true, 64, extra);
    TableHeader h;
    ASSERT_EQ(parse_table(t.bytes.data(), t.bytes.size(), h), TableError::ok);
    for (std::uint32_t k = 1; k + 1 < h.knot_count; ++k) {  // the ends stay at rest (checked)
      const std::size_t at = h.payload_offset + std::size_t{k} * h.knot_stride + kKnotIndexSize;
      for (std::size_t b = at; b + 4 <= at + h.knot_stride - kKnotIndexSize; b += 4) {
        const std::uint32_t x = (k + b / 4) % 2 ? 0x7FFFFFFFu : 0x80000000u;
        for (int i = 0; i < 4; ++i) t.bytes[b + i] = static_cast<std::uint8_t>(x >> (8 * i));
      }
    }
    reseal(t.bytes);
    TableView v;
    ASSERT_EQ(parse_table(t.bytes.data(), t.bytes.size(), h), TableError::ok);
    ASSERT_EQ(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
    const TableInterpolator interp(v);
    bool saturated = false;
    for (std::uint32_t i = 0; i < h.sample_count; ++i) {
      RobotReference ref[2];
      interp.at_with_joints(i, ref);
      saturated = saturated || ref[0].q[0].raw == INT32_MAX || ref[0].q[0].raw == INT32_MIN ||
                  ref[1].velocity[2].raw == INT32_MAX || ref[1].velocity[2].raw == INT32_MIN;
    }
    EXPECT_TRUE(saturated) << "extra " << extra;
  }
}

TEST(TableInterpolation, KnotAtEverySampleMatchesTheHermitePathAtKnots) {
  const SmallTable every = small_table(2, true, 1, 0), every_other = small_table(2, true, 2, 0);
  TableView a, b;
  ASSERT_EQ(a.open(every.bytes.data(), every.bytes.size(), every.expected), TableError::ok);
  ASSERT_EQ(b.open(every_other.bytes.data(), every_other.bytes.size(), every_other.expected), TableError::ok);
  const TableInterpolator ia(a), ib(b);
  RobotReference ra[2], rb[2];
  for (std::uint32_t i = 0; i < a.header().sample_count; i += 2) {
    ia.at_with_joints(i, ra);
    ib.at_with_joints(i, rb);
    for (int r = 0; r < 2; ++r) {
      for (int j = 0; j < 6; ++j) {
        ASSERT_EQ(ra[r].q[j], rb[r].q[j]) << i;
        ASSERT_EQ(ra[r].dq[j], rb[r].dq[j]) << i;
        ASSERT_EQ(ra[r].ddq[j], rb[r].ddq[j]) << i;
        ASSERT_EQ(ra[r].q[j], model::FixedQuantities::Angle::from_raw(a.raw(i, r, 0, 0, j)));
      }
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(ra[r].position[c], rb[r].position[c]);
        ASSERT_EQ(ra[r].acceleration[c], rb[r].acceleration[c]);
        ASSERT_EQ(ra[r].angular_acceleration[c], rb[r].angular_acceleration[c]);
        for (int d = 0; d < 3; ++d) ASSERT_EQ(ra[r].rotation.m[c][d], rb[r].rotation.m[c][d]);
      }
      ASSERT_EQ(ra[r].normal_force, rb[r].normal_force);
    }
  }
}

// The controller's read leaves out the joint signals (the cycle does not use them) and gives every
// other output bit for bit as the full read does, with a knot at every sample and between knots.
TEST(TableInterpolation, TheControllersReadIsTheFullOneWithoutTheJoints) {
  for (const std::uint32_t spacing : {1u, 16u}) {
    const SmallTable t = small_table(2, true, spacing, 1);
    TableView v;
    ASSERT_EQ(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
    const TableInterpolator interp(v);
    bool joints_moved = false;
    for (std::uint32_t i = 0; i < v.header().sample_count; ++i) {
      RobotReference full[2], cycle[2];
      interp.at_with_joints(i, full);
      for (RobotReference& r : cycle) r.q[0] = model::FixedQuantities::Angle::from_raw(12345);  // not zero before
      interp.at(i, cycle);
      for (int r = 0; r < 2; ++r) {
        for (int s = 1; s < kSignalsPerRobot; ++s)
          for (int c = 0; c < kSignalSpecs[s].components; ++c)
            for (int k = 0; k < kSignalSpecs[s].outputs; ++k)
              ASSERT_EQ(output(cycle[r], s, k, c), output(full[r], s, k, c)) << "signal " << s << " sample " << i;
        for (int j = 0; j < 6; ++j) {
          ASSERT_EQ(cycle[r].q[j].raw, 0);
          ASSERT_EQ(cycle[r].dq[j].raw, 0);
          ASSERT_EQ(cycle[r].ddq[j].raw, 0);
          joints_moved = joints_moved || full[r].dq[j].raw != 0;
        }
      }
    }
    EXPECT_TRUE(joints_moved) << "spacing " << spacing;
  }
}

// A refused table (here truncated, so its header is never parsed) leaves the view closed; the
// interpolator over it must still construct and answer at once, with the zero reference: a refused
// controller keeps running its cycle on it (it hung in the constructor before).
TEST(TableInterpolation, AClosedViewGivesTheZeroReference) {
  SmallTable t = small_table(2, true, 16, 0);
  t.bytes.resize(t.bytes.size() / 2);
  TableView v;
  ASSERT_NE(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
  ASSERT_FALSE(v.is_open());
  const TableInterpolator interp(v);
  EXPECT_EQ(interp.sample_count(), 0u);
  for (const std::uint32_t sample : {0u, 1u, 1000u, 0xFFFFFFFFu}) {
    RobotReference ref[kMaxRobots];
    for (RobotReference& r : ref) r.q[0] = model::FixedQuantities::Angle::from_raw(12345);  // not zero before
    interp.at_with_joints(sample, ref);
    for (const RobotReference& r : ref) {
      for (int j = 0; j < 6; ++j) EXPECT_EQ(r.q[j].raw, 0);
      EXPECT_EQ(r.normal_force.raw, 0);
      EXPECT_EQ(r.rotation.m[0][0].raw, 0);
    }
  }
}

TEST(TableInterpolation, HoldsTheFinalStateBeyondTheEnd) {
  const SmallTable t = small_table(1, false, 16, 1);
  TableView v;
  ASSERT_EQ(v.open(t.bytes.data(), t.bytes.size(), t.expected), TableError::ok);
  const TableInterpolator interp(v);
  RobotReference last{}, beyond{};
  interp.at_with_joints(v.header().sample_count - 1, &last);
  interp.at_with_joints(0xFFFFFFFFu, &beyond);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(last.q[j], beyond.q[j]);
    EXPECT_EQ(beyond.dq[j].raw, 0);
  }
}

TEST(TableBuilder, RefusesValuesOutsideTheirFormat) {
  PlanSignals s = test::synthetic_signals(1, false, 0.1);
  s.samples[10][0][0][0][2] = 70;  // rad, beyond Q6.25
  try {
    build_table(s, uniform_layout(s.plan_samples, 1, 0), {kModel, 0});
    FAIL() << "no error";
  } catch (const TableRangeError& e) {
    EXPECT_NE(std::string(e.what()).find("joint_position of robot 1, component 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cograsp::tables
