// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial value and final XOR 0xFFFFFFFF), the
// checksum over a whole interpolation table. The lookup table is computed at compile time; the
// reader runs it once over a table in flash before first use, never in the control cycle.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace cograsp::tables {

namespace detail {

constexpr std::array<std::uint32_t, 256> crc32_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

inline constexpr std::array<std::uint32_t, 256> kCrc32Table = crc32_table();

}  // namespace detail

// Continues a running CRC (start with crc32_init(), finish with crc32_final()).
constexpr std::uint32_t crc32_init() {
  return 0xFFFFFFFFu;
}
constexpr std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) crc = detail::kCrc32Table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return crc;
}
constexpr std::uint32_t crc32_final(std::uint32_t crc) {
  return crc ^ 0xFFFFFFFFu;
}

constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  return crc32_final(crc32_update(crc32_init(), data, size));
}

}  // namespace cograsp::tables
