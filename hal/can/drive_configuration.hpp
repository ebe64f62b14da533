// What the master writes to and reads from one CiA 402 drive before it starts it, step by step as
// CiA 301 and CiA 402 have it:
//   identity     device type 0x1000 (profile 402 checked), identity 0x1018:1..4 (shown by bus up)
//   mode         0x6060 = 10, cyclic synchronous torque
//   timing       SYNC consumer COB-ID 0x1005 = 0x80, SYNC period 0x1006, interpolation time period
//                0x60C2 (value x 10^index s), heartbeat producer 0x1017 and consumer 0x1016:1
//   limits       maximum torque 0x6072 (per mille of rated), quick-stop option code 0x605A
//   each PDO     COB-ID with bit 31 set (invalid), transmission type (1: every SYNC), mapping count 0,
//                the entries, the count, and only then the COB-ID valid again (CiA 301: a mapping is
//                written while its PDO is invalid); CAN FD leaves TPDO2 invalid
//   the node's own writes (from its bus YAML entry)
//   readings     rated torque 0x6076 and encoder increments 0x608F:1 (unless the bus file gives
//                them), error code 0x603F, mode 0x6061
// Fixed capacity, no heap: it runs on the controller.
#pragma once

#include <cstdint>

namespace cograsp::hal::can {

// One SDO transfer: write `value` (size bytes), or with size 0 read the object.
struct SdoStep {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t size = 0;
  std::uint32_t value = 0;
};

// What a node's bus file entry adds to the standard steps and the drive's own figures.
struct NodeSetup {
  static constexpr int kMaxExtraWrites = 16;
  std::uint8_t node = 0;
  std::uint16_t max_torque_permille = 1000;  // 0x6072
  std::int16_t quick_stop_option = 2;        // 0x605A: quick-stop ramp, then switch on disabled
  std::int8_t polarity = 1;                  // -1: position, velocity and torque counted the other way
  std::uint32_t counts_per_rev = 0;          // increments per motor turn; 0: the drive's 0x608F:1
  std::uint32_t rated_torque_mNm = 0;        // 0: the drive's 0x6076
  SdoStep extra[kMaxExtraWrites] = {};
  int extra_count = 0;
};

// The interpolation time period 0x60C2 of a cycle: value (UNSIGNED8) x 10^index s, exactly.
struct InterpolationPeriod {
  std::uint8_t value = 0;
  std::int8_t index = 0;
  bool exact = false;  // false: the cycle has no such form (e.g. 333 µs)
};
constexpr InterpolationPeriod interpolation_period(std::uint32_t cycle_us) {
  std::uint32_t v = cycle_us;
  for (std::int8_t index = -6; index <= 0; ++index, v /= 10) {
    if (v <= 255 && v > 0) return {static_cast<std::uint8_t>(v), index, true};
    if (v % 10 != 0) break;  // dividing further would drop a digit
  }
  return {};
}

struct DriveConfiguration {
  static constexpr int kMaxSteps = 64;
  SdoStep steps[kMaxSteps] = {};
  int count = 0;
};

// The steps for one drive on a bus with the given cycle; `fd`: all feedback in TPDO1.
DriveConfiguration drive_configuration(std::uint8_t node, std::uint32_t cycle_us, bool fd, std::uint16_t heartbeat_ms,
                                       std::uint8_t master_node, const NodeSetup& setup);

}  // namespace cograsp::hal::can
