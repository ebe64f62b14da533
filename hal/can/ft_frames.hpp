// The force/torque sensor's CAN frames (docs/can-bus.md), sent by the sensor node on every SYNC:
// raw counts of fx fy fz mx my mz (i16), a sample counter (u8), per-axis saturation bits (u8,
// bit i: axis i at its range) and a status (u8, bit 0: sensor fault). Classic CAN: TPDO1 (0x180 +
// node) forces, counter, saturation; TPDO2 (0x280 + node) moments, counter, status. CAN FD: one
// 16-byte TPDO1 with everything. Counts become newtons and newton metres in the HAL (calibration
// matrix and bias), not on the bus.
#pragma once

#include <cstdint>

#include "hal/can/frame.hpp"
#include "hal/can/pdo.hpp"

namespace cograsp::hal::can {

struct FtCounts {
  std::int16_t counts[6];  // fx fy fz mx my mz
  std::uint8_t counter;
  std::uint8_t saturated;
  std::uint8_t status;  // bit 0: fault
};

constexpr Frame ft_fd_frame(std::uint8_t node, const FtCounts& s) {
  Frame f;
  f.id = cob::tpdo1 + node, f.length = 16, f.fd = true;
  for (int i = 0; i < 6; ++i) store_u16le(static_cast<std::uint16_t>(s.counts[i]), f.data + 2 * i);
  f.data[12] = s.counter, f.data[13] = s.saturated, f.data[14] = s.status;
  return f;
}

constexpr Frame ft_force_frame(std::uint8_t node, const FtCounts& s) {
  Frame f;
  f.id = cob::tpdo1 + node, f.length = 8;
  for (int i = 0; i < 3; ++i) store_u16le(static_cast<std::uint16_t>(s.counts[i]), f.data + 2 * i);
  f.data[6] = s.counter, f.data[7] = s.saturated;
  return f;
}

constexpr Frame ft_moment_frame(std::uint8_t node, const FtCounts& s) {
  Frame f;
  f.id = cob::tpdo2 + node, f.length = 8;
  for (int i = 0; i < 3; ++i) store_u16le(static_cast<std::uint16_t>(s.counts[3 + i]), f.data + 2 * i);
  f.data[6] = s.counter, f.data[7] = s.status;
  return f;
}

// Decoders fill the parts their frame carries; false for a wrong identifier, length or kind.
constexpr bool decode_ft_fd(const Frame& f, std::uint8_t node, FtCounts& s) {
  if (f.error || !f.fd || f.id != cob::tpdo1 + node || f.length != 16) return false;
  for (int i = 0; i < 6; ++i) s.counts[i] = static_cast<std::int16_t>(load_u16le(f.data + 2 * i));
  s.counter = f.data[12], s.saturated = f.data[13], s.status = f.data[14];
  return true;
}

constexpr bool decode_ft_force(const Frame& f, std::uint8_t node, FtCounts& s, std::uint8_t& counter) {
  if (f.error || f.fd || f.id != cob::tpdo1 + node || f.length != 8) return false;
  for (int i = 0; i < 3; ++i) s.counts[i] = static_cast<std::int16_t>(load_u16le(f.data + 2 * i));
  counter = f.data[6], s.saturated = f.data[7];
  return true;
}

constexpr bool decode_ft_moment(const Frame& f, std::uint8_t node, FtCounts& s, std::uint8_t& counter) {
  if (f.error || f.fd || f.id != cob::tpdo2 + node || f.length != 8) return false;
  for (int i = 0; i < 3; ++i) s.counts[3 + i] = static_cast<std::int16_t>(load_u16le(f.data + 2 * i));
  counter = f.data[6], s.status = f.data[7];
  return true;
}

}  // namespace cograsp::hal::can
