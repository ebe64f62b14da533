// libFuzzer target for the firmware's table reader (clang, -fsanitize=fuzzer,address,undefined).
// Each input is opened as it is, then once more with its size field and CRC repaired, so that the
// fuzzer reaches the checks behind the CRC; a table the reader accepts is interpolated at its first,
// middle, last and a far-out sample, and its values are held against an envelope of every joint
// within ±3 rad, 4 rad/s, 40 rad/s² and a force band of 50…150 N. A crash or a sanitizer report is the failure.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "tables/format/crc32.hpp"
#include "tables/reader/table_envelope.hpp"
#include "tables/reader/table_interpolator.hpp"

namespace {

using namespace cograsp::tables;

void exercise(const std::uint8_t* data, std::size_t size) {
  TableHeader h;
  if (parse_table(data, size, h) != TableError::ok) return;
  TableView v;
  if (v.open(data, size, {h.robots, h.contact, h.period_us, h.model_hash}) != TableError::ok) __builtin_trap();
  const TableInterpolator interp(v);
  RobotReference ref[kMaxRobots];
  for (const std::uint32_t s : {0u, h.sample_count / 2, h.sample_count - 1, 0xFFFFFFFFu})
    interp.at(s, ref), interp.at_with_joints(s, ref);
  TableEnvelope e{};
  for (auto& robot : e.joints)
    for (auto& j : robot) j = {-3 << 25, 3 << 25, 4 << 24, 40 << 18};
  e.normal_force_min = 50 << 15;
  e.normal_force_max = 150 << 15;
  e.penetration_offset_max = 1 << 26;  // 0.25 m
  TableFinding where;
  if (check_table_values(v, e, where) != TableError::ok && where.sample >= h.sample_count) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  exercise(data, size);
  if (size >= kHeaderSize + kCrcSize && size < (1u << 24)) {
    std::vector<std::uint8_t> b(data, data + size);
    const std::uint32_t n = static_cast<std::uint32_t>(size);
    for (int i = 0; i < 4; ++i) b[offset::total_size + i] = static_cast<std::uint8_t>(n >> (8 * i));
    const std::uint32_t crc = crc32(b.data(), size - kCrcSize);
    for (int i = 0; i < 4; ++i) b[size - kCrcSize + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    exercise(b.data(), b.size());
  }
  return 0;
}
