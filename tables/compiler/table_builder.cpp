#include "tables/compiler/table_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tables/format/crc32.hpp"

namespace cograsp::tables {
namespace {

void put_u16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v), b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_u64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
  put_u32(b, at, static_cast<std::uint32_t>(v)), put_u32(b, at + 4, static_cast<std::uint32_t>(v >> 32));
}
void append_u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

std::uint32_t TableLayout::largest_gap() const {
  std::uint32_t g = 0;
  for (std::size_t k = 1; k < knots.size(); ++k) g = std::max(g, knots[k] - knots[k - 1]);
  return g;
}

TableLayout uniform_layout(std::size_t samples, std::uint32_t spacing, int extra_orders) {
  TableLayout l{{0}, extra_orders};
  while (l.knots.back() + 1 < samples) l.knots.push_back(l.knots.back() + spacing);
  if (l.knots.size() < 2) l.knots.push_back(spacing);
  return l;
}

std::size_t table_size(int robots, bool contact, std::size_t knots, int extra_orders) {
  const std::size_t stride = kKnotIndexSize + robot_knot_bytes(contact, extra_orders) * robots;
  return kHeaderSize + kDirectoryEntrySize * robots * signals_per_robot(contact) + stride * knots + kCrcSize;
}

std::vector<std::uint8_t> build_table(const PlanSignals& sig, const TableLayout& l, const TableIdentity& id) {
  const auto knots = static_cast<std::uint32_t>(l.knots.size());
  const int per_robot = signals_per_robot(sig.contact);
  const int signals = sig.robots * per_robot;
  const std::uint32_t stride = kKnotIndexSize + robot_knot_bytes(sig.contact, l.extra_orders) * sig.robots;
  bool valid = knots >= 2 && l.knots[0] == 0 && l.largest_gap() <= kMaxKnotGap;
  for (std::uint32_t k = 1; k < knots && valid; ++k) valid = l.knots[k] > l.knots[k - 1];
  if (!valid) throw std::logic_error("build_table: knots not from 0 up by 1..64 samples");
  if (sig.samples.size() < std::size_t{l.knots.back()} + 1)
    throw std::logic_error("build_table: plan signals not extended to the last knot");

  std::vector<std::uint8_t> b(kHeaderSize, 0);
  for (std::size_t i = 0; i < kMagic.size(); ++i) b[offset::magic + i] = kMagic[i];
  put_u16(b, offset::version, kVersion);
  put_u16(b, offset::header_size, kHeaderSize);
  b[offset::robots] = static_cast<std::uint8_t>(sig.robots);
  b[offset::joints] = kJoints;
  b[offset::signal_count] = static_cast<std::uint8_t>(signals);
  b[offset::extra_orders] = static_cast<std::uint8_t>(l.extra_orders);
  put_u32(b, offset::period_us, sig.period_us);
  put_u32(b, offset::knot_count, knots);
  put_u32(b, offset::largest_gap, l.largest_gap());
  put_u32(b, offset::sample_count, l.knots.back() + 1);
  put_u64(b, offset::model_hash, id.model_hash);
  put_u64(b, offset::scenario_hash, id.scenario_hash);
  put_u32(b, offset::payload_offset, kHeaderSize + kDirectoryEntrySize * signals);
  put_u32(b, offset::payload_size, stride * knots);
  put_u32(b, offset::knot_stride, stride);
  put_u32(b, offset::flags, sig.contact ? kFlagContact : 0u);

  for (int i = 0; i < signals; ++i) {
    const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(i % per_robot)];
    const int orders = stored_orders(s, l.extra_orders);
    std::uint8_t e[kDirectoryEntrySize] = {static_cast<std::uint8_t>(s.kind), static_cast<std::uint8_t>(i / per_robot),
                                           s.components, static_cast<std::uint8_t>(orders), s.outputs};
    for (int k = 0; k < orders; ++k) e[8 + k] = s.frac_bits[k];
    b.insert(b.end(), e, e + kDirectoryEntrySize);
  }

  for (std::uint32_t k = 0; k < knots; ++k) {
    const std::size_t n = l.knots[k];
    append_u32(b, static_cast<std::uint32_t>(n));
    for (int r = 0; r < sig.robots; ++r)
      for (int i = 0; i < per_robot; ++i) {
        const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(i)];
        for (int o = 0; o < stored_orders(s, l.extra_orders); ++o)
          for (int c = 0; c < s.components; ++c) {
            const double x = sig.samples[n][r][i][o][c];
            const double scaled = std::nearbyint(std::ldexp(x, s.frac_bits[o]));
            if (!(scaled >= -2147483648.0 && scaled <= 2147483647.0)) {
              char what[200];
              std::snprintf(what, sizeof what,
                            "%s of robot %d, component %d, derivative order %d = %g at t = %.4f s does not fit "
                            "its Q format (%d fraction bits, |x| < %g)",
                            signal_name(s.kind), r + 1, c + 1, o, x, n * sig.period_us * 1e-6, s.frac_bits[o],
                            std::ldexp(1.0, 31 - s.frac_bits[o]));
              throw TableRangeError(what);
            }
            append_u32(b, static_cast<std::uint32_t>(static_cast<std::int32_t>(scaled)));
          }
      }
  }
  put_u32(b, offset::total_size, static_cast<std::uint32_t>(b.size() + kCrcSize));
  append_u32(b, crc32(b.data(), b.size()));
  return b;
}

}  // namespace cograsp::tables
