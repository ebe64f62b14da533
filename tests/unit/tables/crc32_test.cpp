// CRC-32 against its published check value and independent bitwise computation.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tables/format/crc32.hpp"

namespace cograsp::tables {
namespace {

// The bitwise definition, without the table.
std::uint32_t crc32_bitwise(const std::vector<std::uint8_t>& d) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::uint8_t b : d) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32, CheckValueOfTheStandard) {
  static constexpr std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  static_assert(crc32(text, 9) == 0xCBF43926u);  // the catalogue check value of CRC-32/ISO-HDLC
  EXPECT_EQ(crc32(text, 9), 0xCBF43926u);
  EXPECT_EQ(crc32(text, 0), 0u);
}

TEST(Crc32, MatchesTheBitwiseDefinitionAndCanBeComputedInPieces) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> d(rng() % 600);
    for (auto& b : d) b = static_cast<std::uint8_t>(rng());
    EXPECT_EQ(crc32(d.data(), d.size()), crc32_bitwise(d));
    const std::size_t cut = d.empty() ? 0 : rng() % d.size();
    const std::uint32_t a = crc32_update(crc32_init(), d.data(), cut);
    EXPECT_EQ(crc32_final(crc32_update(a, d.data() + cut, d.size() - cut)), crc32_bitwise(d));
  }
}

TEST(Crc32, EverySingleBitErrorChangesIt) {
  std::vector<std::uint8_t> d(64);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = static_cast<std::uint8_t>(i * 37);
  const std::uint32_t good = crc32(d.data(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      d[i] ^= static_cast<std::uint8_t>(1u << bit);
      EXPECT_NE(crc32(d.data(), d.size()), good);
      d[i] ^= static_cast<std::uint8_t>(1u << bit);
    }
}

}  // namespace
}  // namespace cograsp::tables
