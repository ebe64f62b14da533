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
  // τ = 0, bit for bit); the choice is the table's, not the sample's: every cycle does the same.
  const bool every_sample = hd.knot_spacing == 1;
  const HermiteWeights w = every_sample ? HermiteWeights{} : hermite_weights(num::Fixed<30>::from_raw(tau_[phase]));
  auto evaluate = [&](int r, int signal, std::int32_t(&x)[kMaxOrders][kMaxComponents]) {
    if (every_sample) {
      const SignalSpec& sp = kSignalSpecs[static_cast<std::size_t>(signal)];
      const std::uint8_t* data = view_->signal_data(s, r, signal);
      for (int k = 0; k < sp.outputs; ++k)
        for (int c = 0; c < sp.components; ++c) x[k][c] = load_value(data, k * sp.components + c);
    } else {
      interpolate_signal(*view_, h_, w, knot, r, signal, x);
    }
  };
  for (int r = 0; r < hd.robots; ++r) {
    RobotReference& ref = out[r];
    std::int32_t x[kMaxOrders][kMaxComponents];
    evaluate(r, 0, x);
    for (int j = 0; j < 6; ++j) {
      ref.q[j] = as<FQ::Angle>(x[0][j]);
      ref.dq[j] = as<FQ::AngularVelocity>(x[1][j]);
      ref.ddq[j] = as<FQ::AngularAcceleration>(x[2][j]);
    }
    evaluate(r, 1, x);
    ref.position = {as<FQ::Length>(x[0][0]), as<FQ::Length>(x[0][1]), as<FQ::Length>(x[0][2])};
    ref.velocity = {as<FQ::LinearVelocity>(x[1][0]), as<FQ::LinearVelocity>(x[1][1]), as<FQ::LinearVelocity>(x[1][2])};
    ref.acceleration = {as<FQ::LinearAcceleration>(x[2][0]), as<FQ::LinearAcceleration>(x[2][1]),
                        as<FQ::LinearAcceleration>(x[2][2])};
    evaluate(r, 2, x);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ref.rotation.m[i][j] = as<FQ::Real>(x[0][3 * i + j]);
    evaluate(r, 3, x);
    ref.angular_velocity = {as<FQ::AngularVelocity>(x[0][0]), as<FQ::AngularVelocity>(x[0][1]),
                            as<FQ::AngularVelocity>(x[0][2])};
    ref.angular_acceleration = {as<FQ::AngularAcceleration>(x[1][0]), as<FQ::AngularAcceleration>(x[1][1]),
                                as<FQ::AngularAcceleration>(x[1][2])};
    ref.normal_force = FQ::Force::from_raw(0);
    ref.inverse_root_mass = num::Vec3<FQ::InverseRootMass>::zero();
    ref.inverse_root_inertia = num::Vec3<FQ::InverseRootInertia>::zero();
    ref.penetration_offset = FQ::Length::from_raw(0);
    if (hd.contact) {
      evaluate(r, 4, x);
      ref.normal_force = as<FQ::Force>(x[0][0]);
      evaluate(r, 5, x);
      ref.inverse_root_mass = {as<FQ::InverseRootMass>(x[0][0]), as<FQ::InverseRootMass>(x[0][1]),
                               as<FQ::InverseRootMass>(x[0][2])};
      evaluate(r, 6, x);
      ref.inverse_root_inertia = {as<FQ::InverseRootInertia>(x[0][0]), as<FQ::InverseRootInertia>(x[0][1]),
                                  as<FQ::InverseRootInertia>(x[0][2])};
      evaluate(r, 7, x);
      ref.penetration_offset = as<FQ::Length>(x[0][0]);
    }
  }
}

}  // namespace cograsp::tables
