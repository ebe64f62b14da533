// What goes over CAN every controller cycle, frame by frame: the payload sizes that both the
// SocketCAN backend's codecs and the bus-time budget (bus_time.hpp) use, so the budget counts the
// frames the backend really sends.
//
// A CiA 402 drive in cyclic synchronous torque mode (0x6060 = 10):
//   RPDO1  controlword 0x6040 (u16), target torque 0x6071 (i16, per mille of rated torque 0x6076)
//   TPDO1  statusword 0x6041 (u16), position actual 0x6064 (i32), velocity actual 0x606C (i32)
//          on CAN FD (10 bytes, sent as 12); on classic CAN split into TPDO1 statusword + position
//          (6 bytes) and TPDO2 velocity (4 bytes).
// The F/T sensor (docs/can-bus.md): raw counts of fx fy fz mx my mz (i16 each), a sample
// counter (u8), the per-axis saturation bits (u8); classic CAN: forces + counter + bits, then
// moments + counter + status (8 bytes each); CAN FD: one 16-byte frame.
// Every bus carries one SYNC (COB-ID 0x80, no data) per cycle; every node a heartbeat (1 byte).
#pragma once

#include <array>
#include <cstdint>

namespace cograsp::hal::can {

enum class BusKind : std::uint8_t { classic, fd };

// Payload bytes of the frames one device sends or receives per cycle on a bus of the given kind.
struct CyclicFrames {
  std::array<std::uint8_t, 4> payload;  // bytes of each frame, 0 for unused entries
  int count;
};

constexpr CyclicFrames drive_frames(BusKind kind) {
  return kind == BusKind::fd ? CyclicFrames{{4, 10, 0, 0}, 2} : CyclicFrames{{4, 6, 4, 0}, 3};
}

constexpr CyclicFrames ft_sensor_frames(BusKind kind) {
  return kind == BusKind::fd ? CyclicFrames{{16, 0, 0, 0}, 1} : CyclicFrames{{8, 8, 0, 0}, 2};
}

inline constexpr std::uint8_t kSyncPayload = 0;
inline constexpr std::uint8_t kHeartbeatPayload = 1;

}  // namespace cograsp::hal::can
