// Writes the bytes of a table (docs/table-format.md) for plan signals at chosen knots and a number
// of extra orders. Values that do not fit their Q format are an error naming signal, robot,
// component and time, never saturated silently.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tables/compiler/plan_signals.hpp"

namespace cograsp::tables {

struct TableLayout {
  std::vector<std::uint32_t> knots;  // their samples: 0, then up by 1..kMaxKnotGap
  int extra_orders = 0;              // 0 or 1
  std::uint32_t largest_gap() const;
};

// A knot every `spacing` samples from 0 until the last knot reaches the last of `samples` (padded at
// rest beyond it: extend_at_rest).
TableLayout uniform_layout(std::size_t samples, std::uint32_t spacing, int extra_orders);

struct TableIdentity {
  std::uint64_t model_hash = 0;
  std::uint64_t scenario_hash = 0;
};

class TableRangeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The table's size in bytes.
std::size_t table_size(int robots, bool contact, std::size_t knots, int extra_orders);

// Requires signals.samples to cover the last knot (extend_at_rest) and the knots to be valid.
std::vector<std::uint8_t> build_table(const PlanSignals& signals, const TableLayout& layout, const TableIdentity& id);

}  // namespace cograsp::tables
