// The firmware's view of an interpolation table in flash: checked completely once (open), then read
// in place, no copy, no heap. After a successful open every access is in bounds by construction.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tables/format/table_format.hpp"
#include "tables/reader/table_error.hpp"

namespace cograsp::tables {

// What the controller requires of a table; open refuses anything else.
struct TableExpectation {
  int robots = 2;
  bool contact = true;
  std::uint32_t period_us = 400;
  std::uint64_t model_hash = 0;
};

// The header fields, as parsed.
struct TableHeader {
  int robots = 0;
  int signals = 0;
  int extra_orders = 0;
  bool contact = false;
  std::uint32_t period_us = 0;
  std::uint32_t knot_count = 0;
  std::uint32_t largest_gap = 0;  // controller samples between two knots, at most
  std::uint32_t sample_count = 0;
  std::uint64_t model_hash = 0;
  std::uint64_t scenario_hash = 0;
  std::uint32_t total_size = 0;
  std::uint32_t payload_offset = 0;
  std::uint32_t knot_stride = 0;
};

// Structure only: magic, version, sizes, CRC, layout arithmetic, the directory against the formats
// of table_format.hpp, knot samples (from 0, increasing by 1..largest gap), rest at both ends. For `table inspect` and
// as open's first half.
TableError parse_table(const std::uint8_t* data, std::size_t size, TableHeader& header);

class TableView {
 public:
  // Everything parse_table checks, plus the controller's expectation (robots, contact signals,
  // period, model hash). On error the view stays closed.
  TableError open(const std::uint8_t* data, std::size_t size, const TableExpectation& expected);
  bool is_open() const { return data_ != nullptr; }
  void close() { data_ = nullptr; }
  const TableHeader& header() const { return header_; }

  // The controller sample a knot sits at. Requires is_open() and knot < knot_count.
  std::uint32_t knot_sample(std::uint32_t knot) const {
    return load_u32(data_ + header_.payload_offset + knot * header_.knot_stride);
  }
  // The stored raw value (in the order's Q format of table_format.hpp) of a signal component.
  // Requires is_open() and indices inside the header's ranges.
  std::int32_t raw(std::uint32_t knot, int robot, int signal, int order, int component) const;
  // Where a signal's stored values start at a knot: order k, component c at 4 (k components + c).
  const std::uint8_t* signal_data(std::uint32_t knot, int robot, int signal) const {
    return data_ + header_.payload_offset + knot * header_.knot_stride + kKnotIndexSize +
           static_cast<std::uint32_t>(robot) * robot_bytes_ + signal_offset_[signal];
  }

 private:
  const std::uint8_t* data_ = nullptr;
  TableHeader header_{};
  std::uint32_t robot_bytes_ = 0;
  std::uint32_t signal_offset_[kSignalsPerRobot]{};  // within one robot's block of a knot
};

}  // namespace cograsp::tables
