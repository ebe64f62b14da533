// Writes the bytes of a table (docs/table-format.md) for plan signals at a knot spacing and a number
// of extra orders. Values that do not fit their Q format are an error naming signal, robot,
// component and time, never saturated silently.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tables/compiler/plan_signals.hpp"

namespace cograsp::tables {

struct TableLayout {
  std::uint32_t knot_spacing = 1;  // controller samples per knot interval
  int extra_orders = 0;            // 0 or 1
};

struct TableIdentity {
  std::uint64_t model_hash = 0;
  std::uint64_t scenario_hash = 0;
};

class TableRangeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The number of knots and the table's size in bytes for `samples` controller samples.
std::uint32_t knot_count(std::size_t samples, std::uint32_t knot_spacing);
std::size_t table_size(int robots, bool contact, std::size_t samples, const TableLayout& layout);

// Requires signals.samples to cover (knot_count - 1) * spacing + 1 samples (extend_at_rest).
std::vector<std::uint8_t> build_table(const PlanSignals& signals, const TableLayout& layout, const TableIdentity& id);

}  // namespace cograsp::tables
