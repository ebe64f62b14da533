// One CAN or CAN FD frame as the backends pass it around: identifier, length, data, and the
// receive time. Fixed size (64 data bytes), no heap: the same type in the image and on the host.
#pragma once

#include <cstdint>

namespace cograsp::hal::can {

struct Frame {
  std::uint32_t id = 0;     // 11-bit identifier (COB-ID)
  std::uint8_t length = 0;  // data bytes: 0..8, or a CAN FD length up to 64
  bool fd = false;          // CAN FD frame (with bit-rate switch)
  bool error = false;       // an error frame reported by the controller (no data)
  std::uint8_t data[64] = {};
  std::uint64_t time_ns = 0;  // receive timestamp (0 for frames to send)
};

constexpr std::uint16_t load_u16le(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
constexpr std::uint32_t load_u32le(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
}
constexpr void store_u16le(std::uint16_t v, std::uint8_t* p) {
  p[0] = static_cast<std::uint8_t>(v), p[1] = static_cast<std::uint8_t>(v >> 8);
}
constexpr void store_u32le(std::uint32_t v, std::uint8_t* p) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}

}  // namespace cograsp::hal::can
