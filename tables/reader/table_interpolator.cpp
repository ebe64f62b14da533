#include "tables/reader/table_interpolator.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <utility>

#include "tables/reader/hermite_weights.hpp"

namespace cograsp::tables {
namespace {

constexpr int kMaxComponents = 9;

// A stored little-endian int32 at any alignment: one load on the Cortex-M7/M4 and on the host (both
// little-endian), where the byte-wise load_i32 took seven instructions.
static_assert(std::endian::native == std::endian::little, "the table is little-endian");
std::int32_t load_value(const std::uint8_t* p, int index) {
  std::int32_t v;
  std::memcpy(&v, p + 4 * index, sizeof v);
  return v;
}

template <class T>
T as(std::int32_t raw) {
  return T::from_raw(raw);
}

// The formats a RobotReference field has must be those the table stores.
using FQ = model::FixedQuantities;
static_assert(FQ::Angle::fraction_bits == kSignalSpecs[0].frac_bits[0]);
static_assert(FQ::AngularVelocity::fraction_bits == kSignalSpecs[0].frac_bits[1]);
static_assert(FQ::AngularAcceleration::fraction_bits == kSignalSpecs[0].frac_bits[2]);
static_assert(FQ::Length::fraction_bits == kSignalSpecs[1].frac_bits[0]);
static_assert(FQ::LinearVelocity::fraction_bits == kSignalSpecs[1].frac_bits[1]);
static_assert(FQ::LinearAcceleration::fraction_bits == kSignalSpecs[1].frac_bits[2]);
static_assert(FQ::Real::fraction_bits == kSignalSpecs[2].frac_bits[0]);
static_assert(FQ::AngularVelocity::fraction_bits == kSignalSpecs[3].frac_bits[0]);
static_assert(FQ::AngularAcceleration::fraction_bits == kSignalSpecs[3].frac_bits[1]);
static_assert(FQ::Force::fraction_bits == kSignalSpecs[4].frac_bits[0]);
static_assert(FQ::InverseRootMass::fraction_bits == kSignalSpecs[5].frac_bits[0]);
static_assert(FQ::InverseRootInertia::fraction_bits == kSignalSpecs[6].frac_bits[0]);
static_assert(FQ::Length::fraction_bits == kSignalSpecs[7].frac_bits[0]);
static_assert(FQ::Angle::fraction_bits == kSignalSpecs[8].frac_bits[0]);
static_assert(FQ::AngularVelocity::fraction_bits == kSignalSpecs[8].frac_bits[1]);

// A term of the interpolant of output order k is a stored order k+i at a knot times its weight
// h^i A_{n,i}(τ) (the sign (-1)^i on the right), and the output's raw value is Σ raw · w / 2^29:
// every power of h and every change of format is in the weights, made once per cycle for all the
// components of a signal, so a term costs one multiply-accumulate.
constexpr int kWeightShift = 29;
// |w| <= 2^29 for every term with i >= 1 (no h <= 64 · 400 µs reaches it: the largest is 2^28.3,
// tool velocity from the acceleration at 64 samples). With the i = 0 weights summing to 2^29 and at
// most six others, Σ |w| < 7 · 2^29 + 2, so a sum of int32 values times weights stays inside 64 bits.
constexpr std::int64_t kWeightMax = std::int64_t{1} << kWeightShift;

// The weight of a term with i >= 1: its basis value (Q1.30) times h^i 2^(F_k - F_{k+i}), in Q1.29,
// from h^i / 2 = m 2^-e (`power`) and the change of format dF = F_k - F_{k+i}, a constant of the
// signal. The product's high word (rounded: one SMMULR on the Cortex-M), then a shift; for the large
// weights instead the basis times 2^(32 - e) before the product, at most 8: the basis of a term with
// i >= 1 is below 0.21 (2^27.8 in Q1.30), so it stays inside 31 bits. 64 · 400 µs takes 2^2.7 (tool
// velocity from acceleration); an h far beyond gives wrong but bounded weights, and a table compiled
// so is refused by the compiler's check of its interpolation.
std::int32_t term_weight(std::int32_t basis_q30, const GapPower& power, int dF) {
  const int e0 = power.exponent - dF;
  const bool none = e0 > 62;  // a weight below 2^-32
  const int e = none ? 32 : e0;
  const int shift = e > 32 ? e - 32 : 0, pre = e < 32 ? std::min(32 - e, 3) : 0;
  const std::int32_t mantissa = none ? 0 : power.mantissa, round = shift > 0 ? std::int32_t{1} << (shift - 1) : 0;
  const auto high =
      static_cast<std::int32_t>((std::int64_t{basis_q30 * (std::int32_t{1} << pre)} * mantissa + 0x80000000LL) >> 32);
  const std::int32_t w = (high + round) >> shift;
  constexpr auto max = static_cast<std::int32_t>(kWeightMax);
  return w > max ? max : (w < -max ? -max : w);
}

constexpr int kMaxOutputs = 3;  // orders read of any signal

// The weights of one signal's terms at one phase: [output order k][term i], both robots alike.
struct SignalWeights {
  std::int32_t left[kMaxOutputs][kMaxOrders];
  std::int32_t right[kMaxOutputs][kMaxOrders];
};

// Inlined where the weights are made: GCC's clones of it escaped the stack report's call graph.
template <int S, int K>
[[gnu::always_inline]] inline void signal_weights(const HermiteWeights& basis, const GapPower (&power)[kMaxOrders],
                                                  SignalWeights& w) {
  constexpr SignalSpec s = kSignalSpecs[S];
  for (int k = 0; k < s.outputs; ++k) {
    const int n = K - k;
    w.left[k][0] = (basis.left[n - 1][0].raw + 1) >> 1;  // A_{n,0}(τ) in Q1.29
    w.right[k][0] = (basis.right[n - 1][0].raw + 1) >> 1;
    for (int i = 1; i < n; ++i) {
      const int dF = s.frac_bits[k] - s.frac_bits[k + i];
      w.left[k][i] = term_weight(basis.left[n - 1][i].raw, power[i], dF);
      w.right[k][i] = term_weight(basis.right[n - 1][i].raw, power[i], dF);
    }
  }
}

// One signal (stored orders K) of one robot between knots `knot` and `knot + 1`: out[k][c] in order
// k's format.
template <int S, int K>
void interpolate_signal(const TableView& v, const SignalWeights& w, std::uint32_t knot, int robot,
                        std::int32_t (&out)[kMaxOutputs][kMaxComponents]) {
  constexpr SignalSpec s = kSignalSpecs[S];
  const std::uint8_t* a = v.signal_data(knot, robot, S);
  const std::uint8_t* b = v.signal_data(knot + 1, robot, S);
  for (int c = 0; c < s.components; ++c)
    for (int k = 0; k < s.outputs; ++k) {
      std::int64_t acc = std::int64_t{1} << (kWeightShift - 1);
      for (int i = 0; i < K - k; ++i) {
        acc += std::int64_t{load_value(a, (k + i) * s.components + c)} * w.left[k][i];
        acc += std::int64_t{load_value(b, (k + i) * s.components + c)} * w.right[k][i];
      }
      out[k][c] = num::detail::saturate32(acc >> kWeightShift);
    }
}

// One robot's reference from its signals' values, `value(signal, order, component)` in the formats
// of the table: the stored ones at a knot, or the interpolated ones between knots.
template <class Values>
void fill_reference(bool contact, bool joints, const Values& value, RobotReference& ref) {
  ref.q = {};
  ref.dq = {};
  ref.ddq = {};
  for (int j = 0; j < 6 && joints; ++j) {
    ref.q[j] = as<FQ::Angle>(value(0, 0, j));
    ref.dq[j] = as<FQ::AngularVelocity>(value(0, 1, j));
    ref.ddq[j] = as<FQ::AngularAcceleration>(value(0, 2, j));
  }
  for (int c = 0; c < 3; ++c) {
    ref.position[c] = as<FQ::Length>(value(1, 0, c));
    ref.velocity[c] = as<FQ::LinearVelocity>(value(1, 1, c));
    ref.acceleration[c] = as<FQ::LinearAcceleration>(value(1, 2, c));
    for (int d = 0; d < 3; ++d) ref.rotation.m[c][d] = as<FQ::Real>(value(2, 0, 3 * c + d));
    ref.angular_velocity[c] = as<FQ::AngularVelocity>(value(3, 0, c));
    ref.angular_acceleration[c] = as<FQ::AngularAcceleration>(value(3, 1, c));
  }
  ref.normal_force = FQ::Force::from_raw(0);
  ref.inverse_root_mass = num::Vec3<FQ::InverseRootMass>::zero();
  ref.inverse_root_inertia = num::Vec3<FQ::InverseRootInertia>::zero();
  ref.penetration_offset = FQ::Length::from_raw(0);
  ref.gear_deflection = {};
  ref.gear_deflection_rate = {};
  if (!contact) return;
  ref.normal_force = as<FQ::Force>(value(4, 0, 0));
  for (int c = 0; c < 3; ++c) {
    ref.inverse_root_mass[c] = as<FQ::InverseRootMass>(value(5, 0, c));
    ref.inverse_root_inertia[c] = as<FQ::InverseRootInertia>(value(6, 0, c));
  }
  ref.penetration_offset = as<FQ::Length>(value(7, 0, 0));
  for (int j = 0; j < 6; ++j) {
    ref.gear_deflection[j] = as<FQ::Angle>(value(8, 0, j));
    ref.gear_deflection_rate[j] = as<FQ::AngularVelocity>(value(8, 1, j));
  }
}

// Every robot between knots `knot` and `knot + 1`, with the weights made once for all of them.
template <int E, int... S>
void interpolate_robots(const TableView& v, const HermiteWeights& basis, const GapPower (&power)[kMaxOrders],
                        std::uint32_t knot, bool joints, RobotReference* out, std::integer_sequence<int, S...>) {
  const TableHeader& hd = v.header();
  const int present = signals_per_robot(hd.contact), first = joints ? 0 : 1;
  SignalWeights w[kSignalsPerRobot];
  ((S >= first && S < present ? signal_weights<S, stored_orders(kSignalSpecs[S], E)>(basis, power, w[S]) : void()),
   ...);
  for (int r = 0; r < hd.robots; ++r) {
    std::int32_t x[kSignalsPerRobot][kMaxOutputs][kMaxComponents];  // each entry read is written
    ((S >= first && S < present ? interpolate_signal<S, stored_orders(kSignalSpecs[S], E)>(v, w[S], knot, r, x[S])
                                : void()),
     ...);
    fill_reference(
        hd.contact, joints, [&](int signal, int order, int c) { return x[signal][order][c]; }, out[r]);
  }
}

}  // namespace

TableInterpolator::TableInterpolator(const TableView& view) : view_(&view) {
  if (!view.is_open()) return;  // open checked the largest gap (1..64) and the period (> 0)
  const std::uint32_t period_us = view.header().period_us;
  // h^i / 2 = m 2^-e, m in [2^29, 2^30], for every gap h = g · period and power i (once, outside
  // the cycle): h = g · period_us / 10^6 s = h_mantissa · 2^-h_shift, h_mantissa in [2^30, 2^31].
  for (std::uint32_t g = 1; g <= kMaxKnotGap; ++g) {
    const std::uint64_t num = std::uint64_t{g} * period_us, den = 1000000;
    int h_shift = 0;
    for (int i = 0; i < 64 && (num << h_shift) < (den << 30); ++i) ++h_shift;
    const auto h_mantissa = static_cast<std::int64_t>(((num << h_shift) + den / 2) / den);
    std::int64_t m = std::int64_t{1} << 29;
    int e = 30;
    for (int i = 1; i < kMaxOrders; ++i) {
      m = (m * h_mantissa + (std::int64_t{1} << 30)) >> 31;
      e += h_shift - 31;
      if (m < (std::int64_t{1} << 29)) m <<= 1, ++e;  // back into [2^29, 2^30]
      gap_power_[g][i] = {static_cast<std::int32_t>(m), e};
    }
  }
}

void TableInterpolator::read(std::uint32_t sample, bool joints, RobotReference* out) const {
  if (!view_->is_open()) {  // a refused table: the zero reference (the choice is the table's)
    for (int r = 0; r < kMaxRobots; ++r) out[r] = RobotReference{};
    return;
  }
  const TableHeader& hd = view_->header();
  const std::uint32_t s = std::min(sample, hd.sample_count - 1);
  // With a knot at every sample the stored values are the reference (what the Hermite gives at
  // τ = 0, bit for bit), read in place; the choice is the table's, not the sample's: every cycle does
  // the same.
  if (hd.largest_gap == 1) {
    const int present = signals_per_robot(hd.contact);
    for (int r = 0; r < hd.robots; ++r) {
      const std::uint8_t* data[kSignalsPerRobot];
      for (int i = 0; i < kSignalsPerRobot; ++i) data[i] = view_->signal_data(s, r, i < present ? i : 0);
      fill_reference(
          hd.contact, joints,
          [&](int signal, int order, int c) {
            return load_value(data[signal], order * kSignalSpecs[static_cast<std::size_t>(signal)].components + c);
          },
          out[r]);
    }
    return;
  }
  // The knot interval [knot, knot + 1] that holds s: a binary search of fixed length (20 steps for
  // up to 2^20 knots), the same instructions at every sample.
  const std::uint32_t last = hd.knot_count - 2;
  std::uint32_t knot = 0;
  for (std::uint32_t step = kMaxKnots / 2; step > 0; step >>= 1) {
    const std::uint32_t probe = std::min(knot + step, last);
    knot = view_->knot_sample(probe) <= s ? probe : knot;
  }
  const std::uint32_t at = view_->knot_sample(knot), gap = view_->knot_sample(knot + 1) - at;
  const std::uint32_t phase = std::min(s - at, gap);  // 0..gap
  // τ = phase / gap in Q1.30, rounded, by two 32-bit divisions (the hardware divider): phase · 2^30
  // does not fit 32 bits, so its first 25 bits and then the remainder's last 5.
  const std::uint32_t head = (phase << 25) / gap, rest = (phase << 25) - head * gap;
  const auto tau = static_cast<std::int32_t>((head << 5) + (((rest << 5) + gap / 2) / gap));
  const HermiteWeights basis = hermite_weights(num::Fixed<30>::from_raw(tau));
  if (hd.extra_orders)
    interpolate_robots<1>(*view_, basis, gap_power_[gap], knot, joints, out,
                          std::make_integer_sequence<int, kSignalsPerRobot>{});
  else
    interpolate_robots<0>(*view_, basis, gap_power_[gap], knot, joints, out,
                          std::make_integer_sequence<int, kSignalsPerRobot>{});
}

}  // namespace cograsp::tables
