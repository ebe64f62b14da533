// The boot-time value check (table_envelope.hpp) on tables whose CRC is valid but whose values are
// wrong: each check catches its own edit and names signal, robot, component and sample; a table
// just inside its envelope passes; the absurd table (q at INT32_MAX at every interior
// knot, the planned force at INT32_MIN) is refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "tables/compiler/table_builder.hpp"
#include "tables/format/crc32.hpp"
#include "tables/reader/table_envelope.hpp"
#include "tables/reader/table_view.hpp"
#include "tests/support/synthetic_plan.hpp"

namespace cograsp::tables {
namespace {

constexpr std::uint64_t kModel = 0x0123456789ABCDEFull;
constexpr std::uint32_t kSpacing = 4;

struct Fixture {
  std::vector<std::uint8_t> bytes;
  TableHeader header;
  TableEnvelope envelope;  // each joint's own extremes of the table, exactly (a tight envelope)
};

std::int32_t stored(const std::vector<std::uint8_t>& b, const TableHeader& h, std::uint32_t knot, int robot, int signal,
                    int order, int component) {
  TableView v;
  if (v.open(b.data(), b.size(), {h.robots, h.contact, h.period_us, h.model_hash}) != TableError::ok) return 0;
  return v.raw(knot, robot, signal, order, component);
}

// Where a stored value lives in the bytes (the layout of docs/table-format.md).
std::size_t value_offset(const TableHeader& h, std::uint32_t knot, int robot, int signal, int order, int component) {
  std::size_t off = h.payload_offset + std::size_t{knot} * h.knot_stride + kKnotIndexSize +
                    std::size_t{static_cast<std::uint32_t>(robot)} * robot_knot_bytes(h.contact, h.extra_orders);
  for (int s = 0; s < signal; ++s)
    off += 4u * kSignalSpecs[s].components * static_cast<std::uint32_t>(stored_orders(kSignalSpecs[s], h.extra_orders));
  return off + 4u * static_cast<std::uint32_t>(order * kSignalSpecs[signal].components + component);
}

void store(std::vector<std::uint8_t>& b, std::size_t at, std::int32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(v) >> (8 * i));
  const std::uint32_t crc = crc32(b.data(), b.size() - 4);
  for (int i = 0; i < 4; ++i) b[b.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
}

Fixture make_fixture() {
  PlanSignals s = test::synthetic_signals(2, true, 0.1024);
  // Three knots at rest after the motion.
  const TableLayout motion = uniform_layout(s.plan_samples, kSpacing, 0);
  s.plan_samples = std::size_t{motion.knots.back()} + 3 * kSpacing + 1;
  s.extend_at_rest(s.plan_samples);
  Fixture f;
  f.bytes = build_table(s, uniform_layout(s.plan_samples, kSpacing, 0), {kModel, 42});
  EXPECT_EQ(parse_table(f.bytes.data(), f.bytes.size(), f.header), TableError::ok);
  TableView v;
  EXPECT_EQ(v.open(f.bytes.data(), f.bytes.size(), {2, true, 400, kModel}), TableError::ok);
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < kJoints; ++j) {
      JointEnvelope& e = f.envelope.joints[r][j];
      e = {INT32_MAX, INT32_MIN, 0, 0, 0};
      for (std::uint32_t k = 0; k < f.header.knot_count; ++k) {
        e.q_min = std::min(e.q_min, v.raw(k, r, 0, 0, j));
        e.q_max = std::max(e.q_max, v.raw(k, r, 0, 0, j));
        e.qd_max = std::max(e.qd_max, std::abs(v.raw(k, r, 0, 1, j)));
        e.qdd_max = std::max(e.qdd_max, std::abs(v.raw(k, r, 0, 2, j)));
        e.deflection_max = std::max(e.deflection_max, std::abs(v.raw(k, r, 8, 0, j)));
      }
    }
  for (int r = 0; r < 2; ++r) {
    std::int32_t* bounds[5] = {&f.envelope.tools[r].reach, &f.envelope.tools[r].speed,
                               &f.envelope.tools[r].acceleration, &f.envelope.tools[r].angular_speed,
                               &f.envelope.tools[r].angular_acceleration};
    for (std::uint32_t k = 0; k < f.header.knot_count; ++k)
      for (int c = 0; c < 3; ++c) {
        for (int o = 0; o < 3; ++o) *bounds[o] = std::max(*bounds[o], std::abs(v.raw(k, r, 1, o, c)));
        for (int o = 0; o < 2; ++o) *bounds[3 + o] = std::max(*bounds[3 + o], std::abs(v.raw(k, r, 3, o, c)));
      }
  }
  f.envelope.normal_force_min = 99 << 15;
  f.envelope.normal_force_max = 101 << 15;
  for (int r = 0; r < 2; ++r)
    for (std::uint32_t k = 0; k < f.header.knot_count; ++k)
      f.envelope.penetration_offset_max = std::max(f.envelope.penetration_offset_max, std::abs(v.raw(k, r, 7, 0, 0)));
  return f;
}

TableError check(const std::vector<std::uint8_t>& b, const TableEnvelope& e, TableFinding& where) {
  TableView v;
  const TableError opened = v.open(b.data(), b.size(), {2, true, 400, kModel});
  if (opened != TableError::ok) return opened;
  return check_table_values(v, e, where);
}

TEST(TableEnvelope, ATableExactlyAtItsExtremesPasses) {
  const Fixture f = make_fixture();
  TableFinding where;
  EXPECT_EQ(check(f.bytes, f.envelope, where), TableError::ok);
}

TEST(TableEnvelope, EachCheckCatchesItsOwnEditAndSaysWhere) {
  const Fixture f = make_fixture();
  const std::uint32_t mid = f.header.knot_count / 2;
  struct Case {
    const char* what;
    int robot, signal, order, component;
    std::int32_t value;  // relative to the stored value, or absolute when `absolute`
    bool absolute;
    TableError expected;
    SignalKind signal_kind;
  };
  const JointEnvelope& j3 = f.envelope.joints[1][2];
  const Case cases[] = {
      {"q one LSB above the range", 1, 0, 0, 2, j3.q_max + 1, true, TableError::joint_out_of_range,
       SignalKind::joint_position},
      {"q one LSB below the range", 1, 0, 0, 2, j3.q_min - 1, true, TableError::joint_out_of_range,
       SignalKind::joint_position},
      {"q̇ one LSB beyond its limit", 1, 0, 1, 2, -j3.qd_max - 1, true, TableError::velocity_over_limit,
       SignalKind::joint_position},
      {"q̈ one LSB beyond its limit", 1, 0, 2, 2, j3.qdd_max + 1, true, TableError::acceleration_over_limit,
       SignalKind::joint_position},
      {"tool position beyond reach", 0, 1, 0, 1, f.envelope.tools[0].reach + 1, true, TableError::tool_beyond_reach,
       SignalKind::tool_position},
      {"tool speed", 1, 1, 1, 2, -f.envelope.tools[1].speed - 1, true, TableError::tool_beyond_reach,
       SignalKind::tool_position},
      {"tool acceleration", 1, 1, 2, 0, f.envelope.tools[1].acceleration + 1, true, TableError::tool_beyond_reach,
       SignalKind::tool_position},
      {"tool angular speed", 0, 3, 0, 2, f.envelope.tools[0].angular_speed + 1, true, TableError::tool_beyond_reach,
       SignalKind::tool_angular_velocity},
      {"tool angular acceleration", 1, 3, 1, 1, -f.envelope.tools[1].angular_acceleration - 1, true,
       TableError::tool_beyond_reach, SignalKind::tool_angular_velocity},
      {"rotation entry 1.01", 0, 2, 0, 4, static_cast<std::int32_t>(1.01 * (1 << 30)), true, TableError::not_a_rotation,
       SignalKind::tool_rotation},
      {"planned force 200 N", 1, 4, 0, 0, 200 << 15, true, TableError::force_outside_band, SignalKind::normal_force},
      {"planned force -50 N", 0, 4, 0, 0, -50 * (1 << 15), true, TableError::force_outside_band,
       SignalKind::normal_force},
      {"task inertia 0", 0, 5, 0, 1, 0, true, TableError::not_positive, SignalKind::inverse_root_mass},
      {"task inertia negative", 1, 6, 0, 2, -5, true, TableError::not_positive, SignalKind::inverse_root_inertia},
      {"penetration offset one LSB beyond", 1, 7, 0, 0, f.envelope.penetration_offset_max + 1, true,
       TableError::penetration_out_of_range, SignalKind::penetration_offset},
      {"penetration offset one LSB below", 0, 7, 0, 0, -f.envelope.penetration_offset_max - 1, true,
       TableError::penetration_out_of_range, SignalKind::penetration_offset},
      {"gear deflection one LSB beyond", 1, 8, 0, 2, f.envelope.joints[1][2].deflection_max + 1, true,
       TableError::deflection_out_of_range, SignalKind::gear_deflection},
      {"gear deflection rate beyond q̇_max", 1, 8, 1, 2, -j3.qd_max - 1, true, TableError::deflection_out_of_range,
       SignalKind::gear_deflection},
  };
  for (const Case& c : cases) {
    std::vector<std::uint8_t> b = f.bytes;
    store(b, value_offset(f.header, mid, c.robot, c.signal, c.order, c.component), c.value);
    TableFinding where;
    EXPECT_EQ(check(b, f.envelope, where), c.expected) << c.what;
    EXPECT_EQ(where.signal, c.signal_kind) << c.what;
    EXPECT_EQ(where.robot, c.robot) << c.what;
    EXPECT_EQ(where.component, c.component) << c.what;
    EXPECT_EQ(where.sample, mid * kSpacing) << c.what;
  }
}

// A joint that jumps between two knots farther than its velocity limit allows over the interval,
// while every value stays inside its range: refused as discontinuous at the knot after the jump; a
// step just inside the bound passes.
TEST(TableEnvelope, AJumpBetweenKnotsIsRefusedAndAStepInsideTheBoundPasses) {
  Fixture f = make_fixture();
  const std::uint32_t k = f.header.knot_count - 2;  // at rest, between two knots at rest
  JointEnvelope& e = f.envelope.joints[0][4];
  e.q_min = INT32_MIN, e.q_max = INT32_MAX;
  const std::int32_t q = stored(f.bytes, f.header, k, 0, 0, 0, 4);
  const std::int64_t h_us = std::int64_t{kSpacing} * 400;
  const std::int64_t allowed = std::int64_t{e.qd_max} * 2 * h_us / 1000000;  // in Q6.25 LSB
  // The neighbours of knot k are at rest at the same q: the step to and from it is the edit itself.
  for (const auto& [step, expected] :
       {std::pair{allowed, TableError::ok}, std::pair{allowed + 8, TableError::discontinuous}}) {
    std::vector<std::uint8_t> b = f.bytes;
    store(b, value_offset(f.header, k, 0, 0, 0, 4), static_cast<std::int32_t>(q + step));
    TableFinding where;
    EXPECT_EQ(check(b, f.envelope, where), expected)
        << "step " << step << " LSB, allowed " << allowed << "; found at robot " << int{where.robot} << ", component "
        << int{where.component} << ", sample " << where.sample;
    if (expected != TableError::ok) {
      EXPECT_EQ(where.component, 4);
      EXPECT_EQ(where.sample, k * kSpacing);
    }
  }
}

// The table: CRC valid, q at INT32_MAX at every interior knot, f_N at INT32_MIN.
TEST(TableEnvelope, RefusesTheAbsurdTableWithAValidCrc) {
  const Fixture f = make_fixture();
  std::vector<std::uint8_t> b = f.bytes;
  for (std::uint32_t k = 1; k + 1 < f.header.knot_count; ++k)
    for (int r = 0; r < 2; ++r) {
      for (int j = 0; j < kJoints; ++j) store(b, value_offset(f.header, k, r, 0, 0, j), INT32_MAX);
      store(b, value_offset(f.header, k, r, 4, 0, 0), INT32_MIN);
    }
  TableFinding where;
  EXPECT_EQ(check(b, f.envelope, where), TableError::joint_out_of_range);
  EXPECT_EQ(where.sample, kSpacing);  // the first interior knot
  std::vector<std::uint8_t> force_only = f.bytes;
  store(force_only, value_offset(f.header, 1, 1, 4, 0, 0), INT32_MIN);
  EXPECT_EQ(check(force_only, f.envelope, where), TableError::force_outside_band);
  EXPECT_EQ(where.robot, 1);
}

}  // namespace
}  // namespace cograsp::tables
