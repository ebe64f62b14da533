// The cyclic CANopen frames of a CiA 402 drive and the NMT, SYNC, EMCY and heartbeat frames the
// master sends and watches (CiA 301 predefined connection set, node ids 1..127). Encoders build the
// frame; decoders check identifier and length and refuse anything else (a wrong DLC is a fault the
// master reports, never a misread value). Layouts: hal/can/frame_layout.hpp.
#pragma once

#include <cstdint>

#include "hal/can/frame.hpp"

namespace cograsp::hal::can {

namespace cob {
inline constexpr std::uint32_t nmt = 0x000;
inline constexpr std::uint32_t sync = 0x080;
inline constexpr std::uint32_t emcy = 0x080;   // + node
inline constexpr std::uint32_t tpdo1 = 0x180;  // + node
inline constexpr std::uint32_t rpdo1 = 0x200;
inline constexpr std::uint32_t tpdo2 = 0x280;
inline constexpr std::uint32_t heartbeat = 0x700;
}  // namespace cob

enum class NmtCommand : std::uint8_t {
  start = 0x01,
  stop = 0x02,
  enter_pre_operational = 0x80,
  reset_node = 0x81,
  reset_communication = 0x82
};
enum class NmtState : std::uint8_t { boot_up = 0x00, stopped = 0x04, operational = 0x05, pre_operational = 0x7F };

struct DriveCommandPdo {
  std::uint16_t controlword;            // 0x6040
  std::int16_t target_torque_permille;  // 0x6071, of the rated torque 0x6076
};

struct DriveFeedbackPdo {
  std::uint16_t statusword;  // 0x6041
  std::int32_t position;     // 0x6064, encoder increments
  std::int32_t velocity;     // 0x606C, increments per second
};

struct Emergency {
  std::uint16_t error_code;     // CiA 301 / 402 error code (0 = error reset / no error)
  std::uint8_t error_register;  // 0x1001
};

constexpr Frame nmt_frame(NmtCommand c, std::uint8_t node) {
  Frame f;
  f.id = cob::nmt, f.length = 2, f.data[0] = static_cast<std::uint8_t>(c), f.data[1] = node;
  return f;
}

constexpr Frame sync_frame() {
  Frame f;
  f.id = cob::sync, f.length = 0;
  return f;
}

constexpr Frame rpdo_frame(std::uint8_t node, const DriveCommandPdo& p) {
  Frame f;
  f.id = cob::rpdo1 + node, f.length = 4;
  store_u16le(p.controlword, f.data);
  store_u16le(static_cast<std::uint16_t>(p.target_torque_permille), f.data + 2);
  return f;
}

constexpr bool decode_rpdo(const Frame& f, std::uint8_t node, DriveCommandPdo& p) {
  if (f.error || f.id != cob::rpdo1 + node || f.length != 4) return false;
  p = {load_u16le(f.data), static_cast<std::int16_t>(load_u16le(f.data + 2))};
  return true;
}

// CAN FD: statusword, position and velocity in one TPDO of 10 bytes, sent as 12.
constexpr Frame tpdo_fd_frame(std::uint8_t node, const DriveFeedbackPdo& p) {
  Frame f;
  f.id = cob::tpdo1 + node, f.length = 12, f.fd = true;
  store_u16le(p.statusword, f.data);
  store_u32le(static_cast<std::uint32_t>(p.position), f.data + 2);
  store_u32le(static_cast<std::uint32_t>(p.velocity), f.data + 6);
  return f;
}

constexpr bool decode_tpdo_fd(const Frame& f, std::uint8_t node, DriveFeedbackPdo& p) {
  if (f.error || !f.fd || f.id != cob::tpdo1 + node || f.length != 12) return false;
  p = {load_u16le(f.data), static_cast<std::int32_t>(load_u32le(f.data + 2)),
       static_cast<std::int32_t>(load_u32le(f.data + 6))};
  return true;
}

// Classic CAN: TPDO1 statusword and position (6 bytes), TPDO2 velocity (4 bytes).
constexpr Frame tpdo1_frame(std::uint8_t node, const DriveFeedbackPdo& p) {
  Frame f;
  f.id = cob::tpdo1 + node, f.length = 6;
  store_u16le(p.statusword, f.data);
  store_u32le(static_cast<std::uint32_t>(p.position), f.data + 2);
  return f;
}

constexpr Frame tpdo2_frame(std::uint8_t node, const DriveFeedbackPdo& p) {
  Frame f;
  f.id = cob::tpdo2 + node, f.length = 4;
  store_u32le(static_cast<std::uint32_t>(p.velocity), f.data);
  return f;
}

constexpr bool decode_tpdo1(const Frame& f, std::uint8_t node, DriveFeedbackPdo& p) {
  if (f.error || f.fd || f.id != cob::tpdo1 + node || f.length != 6) return false;
  p.statusword = load_u16le(f.data), p.position = static_cast<std::int32_t>(load_u32le(f.data + 2));
  return true;
}

constexpr bool decode_tpdo2(const Frame& f, std::uint8_t node, DriveFeedbackPdo& p) {
  if (f.error || f.fd || f.id != cob::tpdo2 + node || f.length != 4) return false;
  p.velocity = static_cast<std::int32_t>(load_u32le(f.data));
  return true;
}

constexpr Frame emcy_frame(std::uint8_t node, const Emergency& e) {
  Frame f;
  f.id = cob::emcy + node, f.length = 8;
  store_u16le(e.error_code, f.data);
  f.data[2] = e.error_register;
  return f;
}

constexpr bool decode_emcy(const Frame& f, std::uint8_t node, Emergency& e) {
  if (f.error || f.id != cob::emcy + node || f.length != 8) return false;
  e = {load_u16le(f.data), f.data[2]};
  return true;
}

constexpr Frame heartbeat_frame(std::uint8_t node, NmtState s) {
  Frame f;
  f.id = cob::heartbeat + node, f.length = 1, f.data[0] = static_cast<std::uint8_t>(s);
  return f;
}

// The heartbeat's state, or false for a malformed one (wrong length, a state the standard has not).
constexpr bool decode_heartbeat(const Frame& f, std::uint8_t node, NmtState& s) {
  if (f.error || f.id != cob::heartbeat + node || f.length != 1) return false;
  const std::uint8_t v = f.data[0] & 0x7F;  // bit 7: the toggle of node guarding
  if (v != 0x00 && v != 0x04 && v != 0x05 && v != 0x7F) return false;
  s = static_cast<NmtState>(v);
  return true;
}

}  // namespace cograsp::hal::can
