// The interpolation table's binary layout (docs/table-format.md), shared by the host compiler and the
// firmware reader: little-endian, a 64-byte header, a directory of signals, the knots, a CRC-32.
//
// A signal is a vector quantity with its time derivatives stored at every knot (orders 0..K-1, each
// in its own Q format); the reader interpolates order k between two knots by the two-point Hermite
// polynomial of orders k..K-1. Knots sit at controller samples, 1 to 64 samples apart, so that they
// can crowd where the motion's jerk jumps and spread where it is smooth. Which signals a controller
// reads, in which formats, is fixed here at compile time: the reader refuses a table whose
// directory differs.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace cograsp::tables {

inline constexpr std::array<std::uint8_t, 4> kMagic{'C', 'G', 'T', 'B'};
inline constexpr std::uint16_t kVersion = 4;
inline constexpr std::uint32_t kHeaderSize = 64;
inline constexpr std::uint32_t kDirectoryEntrySize = 12;
inline constexpr std::uint32_t kCrcSize = 4;
inline constexpr std::uint32_t kKnotIndexSize = 4;  // each knot starts with its sample index
inline constexpr int kMaxOrders = 4;
inline constexpr int kMaxRobots = 2;
inline constexpr int kJoints = 6;
inline constexpr std::uint32_t kMaxKnotGap = 64;      // controller samples between two knots
inline constexpr std::uint32_t kMaxKnots = 1u << 20;  // about 7 minutes at 400 µs per knot

// Byte offsets of the header fields.
namespace offset {
inline constexpr std::size_t magic = 0;            // 4 bytes "CGTB"
inline constexpr std::size_t version = 4;          // u16
inline constexpr std::size_t header_size = 6;      // u16, 64
inline constexpr std::size_t total_size = 8;       // u32, the whole table including the CRC
inline constexpr std::size_t robots = 12;          // u8
inline constexpr std::size_t joints = 13;          // u8, 6
inline constexpr std::size_t signal_count = 14;    // u8
inline constexpr std::size_t extra_orders = 15;    // u8, 0 or 1: orders stored beyond those read
inline constexpr std::size_t period_us = 16;       // u32, the controller period
inline constexpr std::size_t knot_count = 20;      // u32
inline constexpr std::size_t largest_gap = 24;     // u32, the most controller samples between two knots
inline constexpr std::size_t sample_count = 28;    // u32, the last knot's sample + 1
inline constexpr std::size_t model_hash = 32;      // u64, tables::model_hash of the robots
inline constexpr std::size_t scenario_hash = 40;   // u64, FNV-1a of the scenario file
inline constexpr std::size_t payload_offset = 48;  // u32, header + directory
inline constexpr std::size_t payload_size = 52;    // u32, knot_count * knot_stride
inline constexpr std::size_t knot_stride = 56;     // u32, bytes per knot
inline constexpr std::size_t flags = 60;           // u32, bit 0: contact signals present
}  // namespace offset

inline constexpr std::uint32_t kFlagContact = 1u;

enum class SignalKind : std::uint8_t {
  joint_position = 1,         // q_d (with the virtual penetration in it), rad; reads q, q', q''
  tool_position = 2,          // r_E,d of the contact frame in the robot's base frame, m; reads r, v, a
  tool_rotation = 3,          // R_E,d, base frame, row-major; reads R
  tool_angular_velocity = 4,  // ω_E,d, base frame, rad/s; reads ω, ω'
  normal_force = 5,           // planned f_N at the robot's contact, N; reads f_N
  // The admittance's task inertia along the plan, 1/√diag Λ_E(q_d) in the contact frame (eq. 38
  // without k_M): linear rows in kg^-1/2, angular rows in (kg m²)^-1/2; reads the value.
  inverse_root_mass = 6,
  inverse_root_inertia = 7,
  // The motion-aware virtual penetration (issue 20): Δx(t) − Δx0 along the contact normal, m, whose
  // closed-loop f_N is the planned normal force; reads the value.
  penetration_offset = 8,
  // The gears' planned deflection τ/K (the link-side torque of the plan over the gear stiffness; zero
  // for rigid drives) and its rate, rad and rad/s: how far the motors lead the links; reads both.
  gear_deflection = 9,
};

// What the reader expects of a signal: components, orders it reads, whether one more order may be
// stored for a higher-degree interpolation, and the Q format (fraction bits of an int32) per order.
// The extra order of a signal read as a value only (σ, Δx) is its rate: cubic instead of linear
// between knots; that of the gears' deflection is δ̈.
struct SignalSpec {
  SignalKind kind;
  std::uint8_t components;
  std::uint8_t outputs;
  std::uint8_t extra_available;
  std::array<std::uint8_t, kMaxOrders> frac_bits;
};

// The formats are those of model::FixedQuantities (Angle Q6.25, AngularVelocity Q7.24,
// AngularAcceleration Q13.18, Length Q3.28, LinearVelocity Q7.24, LinearAcceleration Q14.17,
// Real Q1.30, Force Q16.15, InverseRootMass Q4.28, InverseRootInertia Q6.26) plus the extra orders,
// stored only for the interpolation: jerks Q17.14 rad/s³ (±131072) and Q18.13 m/s³ (±262144), the
// task inertia's rates Q8.24 kg^-1/2/s and Q10.22 (kg m²)^-1/2/s.
inline constexpr int kSignalsPerRobot = 9;
inline constexpr int kMotionSignals = 4;  // the first four; the rest only in tables with contacts
inline constexpr std::array<SignalSpec, kSignalsPerRobot> kSignalSpecs{{
    {SignalKind::joint_position, 6, 3, 1, {25, 24, 18, 14}},
    {SignalKind::tool_position, 3, 3, 1, {28, 24, 17, 13}},
    {SignalKind::tool_rotation, 9, 1, 1, {30, 24, 0, 0}},
    {SignalKind::tool_angular_velocity, 3, 2, 1, {24, 18, 14, 0}},
    {SignalKind::normal_force, 1, 1, 0, {15, 0, 0, 0}},
    {SignalKind::inverse_root_mass, 3, 1, 1, {28, 24, 0, 0}},
    {SignalKind::inverse_root_inertia, 3, 1, 1, {26, 22, 0, 0}},
    {SignalKind::penetration_offset, 1, 1, 1, {28, 24, 0, 0}},
    {SignalKind::gear_deflection, 6, 2, 1, {25, 24, 18, 0}},
}};

constexpr const SignalSpec& spec_of(SignalKind k) {
  return kSignalSpecs[static_cast<std::size_t>(k) - 1];
}

// The signal's name as docs/table-format.md and `table inspect` give it.
constexpr const char* signal_name(SignalKind k) {
  switch (k) {
    case SignalKind::joint_position:
      return "joint_position";
    case SignalKind::tool_position:
      return "tool_position";
    case SignalKind::tool_rotation:
      return "tool_rotation";
    case SignalKind::tool_angular_velocity:
      return "tool_angular_velocity";
    case SignalKind::normal_force:
      return "normal_force";
    case SignalKind::inverse_root_mass:
      return "inverse_root_mass";
    case SignalKind::inverse_root_inertia:
      return "inverse_root_inertia";
    case SignalKind::penetration_offset:
      return "penetration_offset";
    case SignalKind::gear_deflection:
      return "gear_deflection";
  }
  return "unknown";
}

// Signals per robot present in a table: all, or only the motion without contacts.
constexpr int signals_per_robot(bool contact) {
  return contact ? kSignalsPerRobot : kMotionSignals;
}

// Stored orders of a signal in a table with `extra` extra orders.
constexpr int stored_orders(const SignalSpec& s, int extra) {
  return s.outputs + (s.extra_available ? extra : 0);
}

// Bytes of one robot's signals at one knot.
constexpr std::uint32_t robot_knot_bytes(bool contact, int extra) {
  std::uint32_t b = 0;
  for (int i = 0; i < signals_per_robot(contact); ++i)
    b += 4u * kSignalSpecs[i].components * static_cast<std::uint32_t>(stored_orders(kSignalSpecs[i], extra));
  return b;
}

// Little-endian access without alignment assumptions (the table may sit anywhere in flash).
constexpr std::uint32_t load_u32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
}
constexpr std::uint16_t load_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
constexpr std::uint64_t load_u64(const std::uint8_t* p) {
  return std::uint64_t{load_u32(p)} | (std::uint64_t{load_u32(p + 4)} << 32);
}
constexpr std::int32_t load_i32(const std::uint8_t* p) {
  return static_cast<std::int32_t>(load_u32(p));  // two's complement (C++20)
}

}  // namespace cograsp::tables
