// FNV-1a, 64 bit: the hash a table carries of the robot models and the scenario it was made for.
// Not a checksum (the CRC-32 guards the bytes) but a name: two different models get different names
// with overwhelming probability, and the firmware can compute it of its own model at boot.
#pragma once

#include <cstddef>
#include <cstdint>

namespace cograsp::tables {

class Fnv1a64 {
 public:
  constexpr void add_byte(std::uint8_t b) {
    state_ ^= b;
    state_ *= 0x100000001B3ull;
  }
  constexpr void add_bytes(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) add_byte(data[i]);
  }
  constexpr void add_u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) add_byte(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  constexpr std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xCBF29CE484222325ull;
};

}  // namespace cograsp::tables
