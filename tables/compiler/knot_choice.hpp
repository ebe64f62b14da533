// Where a table's knots go: greedily, from each knot the longest gap (up to `max_gap` samples) whose
// two-point Hermite interpolant of the knots' values as the table stores them (rounded to their
// formats, in double: the compiler's model of the firmware's reader) keeps `margin` times every
// tolerance at every sample inside it, to the plan's last sample. The compiler then holds the
// firmware's own interpolation of the chosen knots against the plan (table_compiler.hpp).
#pragma once

#include <cstdint>

#include "tables/compiler/plan_signals.hpp"
#include "tables/compiler/table_builder.hpp"
#include "tables/compiler/tolerances.hpp"

namespace cograsp::tables {

TableLayout choose_knots(const PlanSignals& signals, int extra_orders, const Tolerances& tolerances, double margin,
                         std::uint32_t max_gap);

}  // namespace cograsp::tables
