#include "tables/reader/table_interpolator.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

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

// One signal of one robot between knots `knot` and `knot + 1`: out[k][c] in order k's format.
void interpolate_signal(const TableView& v, const TimeStep& h, const HermiteWeights& w, std::uint32_t knot, int robot,
                        int signal, std::int32_t (&out)[kMaxOrders][kMaxComponents]) {
  const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(signal)];
  const int K = stored_orders(s, v.header().extra_orders);
  for (int c = 0; c < s.components; ++c) {
    // scaled[side][j][l] = f^(j) h^l in the format of order j - l (l <= j).
    std::int32_t scaled[2][kMaxOrders][kMaxOrders] = {};
    for (int side = 0; side < 2; ++side)
      for (int j = 0; j < K; ++j) {
        scaled[side][j][0] =
            load_value(v.signal_data(knot + static_cast<std::uint32_t>(side), robot, signal), j * s.components + c);
        for (int l = 1; l <= j; ++l) {
          const int shift = h.shift + s.frac_bits[j - l + 1] - s.frac_bits[j - l];
          scaled[side][j][l] = num::detail::rescale(std::int64_t{scaled[side][j][l - 1]} * h.mantissa, shift);
        }
      }
    for (int k = 0; k < s.outputs; ++k) {
      const int n = K - k;
      std::int64_t acc = 0;
      for (int i = 0; i < n; ++i) {
        acc = num::detail::add_saturating64(acc, std::int64_t{scaled[0][k + i][i]} * w.left[n - 1][i]);
        acc = num::detail::add_saturating64(acc, std::int64_t{scaled[1][k + i][i]} * w.right[n - 1][i]);
      }
      out[k][c] = num::detail::rescale(acc, 30);
    }
  }
}

// One robot's reference from its signals' values, `value(signal, order, component)` in the formats
// of the table: the stored ones at a knot, or the interpolated ones between knots.
template <class Values>
void fill_reference(bool contact, const Values& value, RobotReference& ref) {
  for (int j = 0; j < 6; ++j) {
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

}  // namespace

TableInterpolator::TableInterpolator(const TableView& view) : view_(&view) {
  if (!view.is_open()) return;  // open checked spacing (1..64) and period (> 0)
  const TableHeader& hd = view.header();
  // h = spacing · period_us / 10^6 s as a 31-bit mantissa (once, outside the cycle).
  const std::uint64_t num = std::uint64_t{hd.knot_spacing} * hd.period_us, den = 1000000;
  int shift = 0;
  for (int i = 0; i < 64 && (num << shift) < (den << 30); ++i) ++shift;
  h_ = {static_cast<std::int64_t>(((num << shift) + den / 2) / den), shift};
  for (std::uint32_t j = 0; j <= hd.knot_spacing && j <= kMaxKnotSpacing; ++j)
    tau_[j] = static_cast<std::int32_t>(((std::uint64_t{j} << 30) + hd.knot_spacing / 2) / hd.knot_spacing);
}

void TableInterpolator::at(std::uint32_t sample, RobotReference* out) const {
  if (!view_->is_open()) {  // a refused table: the zero reference (the choice is the table's)
    for (int r = 0; r < kMaxRobots; ++r) out[r] = RobotReference{};
    return;
  }
  const TableHeader& hd = view_->header();
  const std::uint32_t s = std::min(sample, hd.sample_count - 1);
  const std::uint32_t knot = std::min(s / hd.knot_spacing, hd.knot_count - 2);
  const std::uint32_t phase = s - knot * hd.knot_spacing;  // 0..spacing
  // With a knot at every sample the stored values are the reference (what the Hermite gives at
  // τ = 0, bit for bit), read in place; the choice is the table's, not the sample's: every cycle does
  // the same.
  if (hd.knot_spacing == 1) {
    const int present = signals_per_robot(hd.contact);
    for (int r = 0; r < hd.robots; ++r) {
      const std::uint8_t* data[kSignalsPerRobot];
      for (int i = 0; i < kSignalsPerRobot; ++i) data[i] = view_->signal_data(s, r, i < present ? i : 0);
      fill_reference(
          hd.contact,
          [&](int signal, int order, int c) {
            return load_value(data[signal], order * kSignalSpecs[static_cast<std::size_t>(signal)].components + c);
          },
          out[r]);
    }
    return;
  }
  const HermiteWeights w = hermite_weights(num::Fixed<30>::from_raw(tau_[phase]));
  for (int r = 0; r < hd.robots; ++r) {
    std::int32_t x[kSignalsPerRobot][kMaxOrders][kMaxComponents] = {};
    for (int i = 0; i < signals_per_robot(hd.contact); ++i) interpolate_signal(*view_, h_, w, knot, r, i, x[i]);
    fill_reference(
        hd.contact, [&](int signal, int order, int c) { return x[signal][order][c]; }, out[r]);
  }
}

}  // namespace cograsp::tables
