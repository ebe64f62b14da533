#include "tables/reader/table_view.hpp"

#include "tables/format/crc32.hpp"

namespace cograsp::tables {
namespace {

// Velocities and accelerations at the first and last knot must be zero to within this many LSB.
constexpr std::int32_t kRestToleranceLsb = 64;

// The orders of each signal that are rates of motion (zero at rest).
constexpr bool is_rate(SignalKind k, int order) {
  switch (k) {
    case SignalKind::joint_position:
    case SignalKind::tool_position:
      return order == 1 || order == 2;
    case SignalKind::tool_rotation:
      return order == 1;
    case SignalKind::tool_angular_velocity:
      return order == 0 || order == 1;
    case SignalKind::gear_deflection:
      return order == 1;
    case SignalKind::normal_force:
    case SignalKind::inverse_root_mass:
    case SignalKind::inverse_root_inertia:
    case SignalKind::penetration_offset:
      return false;
  }
  return false;
}

std::int32_t magnitude(std::int32_t x) {
  return x < 0 ? (x == INT32_MIN ? INT32_MAX : -x) : x;
}

}  // namespace

TableError parse_table(const std::uint8_t* data, std::size_t size, TableHeader& h) {
  h = TableHeader{};
  if (data == nullptr || size < kHeaderSize + kCrcSize) return TableError::too_short;
  for (std::size_t i = 0; i < kMagic.size(); ++i)
    if (data[offset::magic + i] != kMagic[i]) return TableError::bad_magic;
  if (load_u16(data + offset::version) != kVersion) return TableError::bad_version;
  if (load_u16(data + offset::header_size) != kHeaderSize) return TableError::bad_header_size;
  h.total_size = load_u32(data + offset::total_size);
  if (h.total_size != size) return TableError::size_mismatch;
  const std::uint32_t stored_crc = load_u32(data + size - kCrcSize);
  if (crc32(data, size - kCrcSize) != stored_crc) return TableError::bad_crc;

  h.robots = data[offset::robots];
  if (h.robots < 1 || h.robots > kMaxRobots) return TableError::bad_robot_count;
  if (data[offset::joints] != kJoints) return TableError::bad_joint_count;
  const std::uint32_t flags = load_u32(data + offset::flags);
  if ((flags & ~kFlagContact) != 0) return TableError::bad_flags;
  h.contact = (flags & kFlagContact) != 0;
  h.extra_orders = data[offset::extra_orders];
  if (h.extra_orders > 1) return TableError::bad_extra_orders;
  h.signals = data[offset::signal_count];
  if (h.signals != h.robots * signals_per_robot(h.contact)) return TableError::signal_mismatch;
  h.period_us = load_u32(data + offset::period_us);
  if (h.period_us == 0 || h.period_us > 1000000) return TableError::wrong_period;
  h.knot_count = load_u32(data + offset::knot_count);
  h.largest_gap = load_u32(data + offset::largest_gap);
  h.sample_count = load_u32(data + offset::sample_count);
  if (h.largest_gap < 1 || h.largest_gap > kMaxKnotGap) return TableError::bad_largest_gap;
  if (h.knot_count < 2 || h.knot_count > kMaxKnots) return TableError::bad_knot_count;
  if (h.sample_count < h.knot_count ||
      std::uint64_t{h.sample_count} > std::uint64_t{h.knot_count - 1} * h.largest_gap + 1)
    return TableError::bad_sample_count;
  h.model_hash = load_u64(data + offset::model_hash);
  h.scenario_hash = load_u64(data + offset::scenario_hash);

  // Layout: header, directory, knots, CRC, and nothing else.
  h.payload_offset = load_u32(data + offset::payload_offset);
  h.knot_stride = load_u32(data + offset::knot_stride);
  const std::uint32_t payload_size = load_u32(data + offset::payload_size);
  const std::uint32_t robot_bytes = robot_knot_bytes(h.contact, h.extra_orders);
  const std::uint64_t directory_end = kHeaderSize + std::uint64_t{kDirectoryEntrySize} * h.signals;
  if (h.payload_offset != directory_end || h.knot_stride != kKnotIndexSize + robot_bytes * h.robots ||
      std::uint64_t{payload_size} != std::uint64_t{h.knot_stride} * h.knot_count ||
      std::uint64_t{h.payload_offset} + payload_size + kCrcSize != size)
    return TableError::bad_payload_layout;

  // The directory: signal by signal, as table_format.hpp fixes them.
  const int per_robot = signals_per_robot(h.contact);
  for (int i = 0; i < h.signals; ++i) {
    const std::uint8_t* e = data + kHeaderSize + kDirectoryEntrySize * static_cast<std::uint32_t>(i);
    const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(i % per_robot)];
    const int orders = stored_orders(s, h.extra_orders);
    bool same = e[0] == static_cast<std::uint8_t>(s.kind) && e[1] == i / per_robot && e[2] == s.components &&
                e[3] == orders && e[4] == s.outputs && e[5] == 0 && e[6] == 0 && e[7] == 0;
    for (int k = 0; k < kMaxOrders; ++k) same = same && e[8 + k] == (k < orders ? s.frac_bits[k] : 0);
    if (!same) return TableError::signal_mismatch;
  }

  // Knots from sample 0 to the last, each 1..largest gap after the one before, the largest gap among
  // them; the motion starts and ends at rest.
  const std::uint8_t* payload = data + h.payload_offset;
  std::uint32_t previous = load_u32(payload), widest = 0;
  if (previous != 0) return TableError::knot_not_monotonic;
  for (std::uint32_t k = 1; k < h.knot_count; ++k) {
    const std::uint32_t at = load_u32(payload + std::uint64_t{k} * h.knot_stride);
    if (at <= previous || at - previous > h.largest_gap) return TableError::knot_not_monotonic;
    widest = at - previous > widest ? at - previous : widest;
    previous = at;
  }
  if (widest != h.largest_gap) return TableError::knot_not_monotonic;
  if (previous + 1 != h.sample_count) return TableError::bad_sample_count;
  for (const std::uint32_t k : {std::uint32_t{0}, h.knot_count - 1}) {
    const std::uint8_t* p = payload + std::uint64_t{k} * h.knot_stride + kKnotIndexSize;
    for (int r = 0; r < h.robots; ++r)
      for (int i = 0; i < per_robot; ++i) {
        const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(i)];
        for (int o = 0; o < stored_orders(s, h.extra_orders); ++o)
          for (int c = 0; c < s.components; ++c, p += 4)
            if (is_rate(s.kind, o) && magnitude(load_i32(p)) > kRestToleranceLsb) return TableError::not_at_rest;
      }
  }
  return TableError::ok;
}

TableError TableView::open(const std::uint8_t* data, std::size_t size, const TableExpectation& expected) {
  data_ = nullptr;
  TableHeader h;
  const TableError e = parse_table(data, size, h);
  if (e != TableError::ok) return e;
  if (h.robots != expected.robots) return TableError::bad_robot_count;
  if (h.contact != expected.contact) return TableError::bad_flags;
  if (h.period_us != expected.period_us) return TableError::wrong_period;
  if (h.model_hash != expected.model_hash) return TableError::model_mismatch;
  header_ = h;
  robot_bytes_ = robot_knot_bytes(h.contact, h.extra_orders);
  std::uint32_t off = 0;
  for (int i = 0; i < signals_per_robot(h.contact); ++i) {
    signal_offset_[i] = off;
    const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(i)];
    off += 4u * s.components * static_cast<std::uint32_t>(stored_orders(s, h.extra_orders));
  }
  data_ = data;
  return TableError::ok;
}

std::int32_t TableView::raw(std::uint32_t knot, int robot, int signal, int order, int component) const {
  const SignalSpec& s = kSignalSpecs[static_cast<std::size_t>(signal)];
  return load_i32(signal_data(knot, robot, signal) + 4u * static_cast<std::uint32_t>(order * s.components + component));
}

}  // namespace cograsp::tables
