// `cograsp table compile|inspect|verify`: a plan directory into table.bin and table.cpp, with the
// knots and the interpolation degree chosen so that the firmware's own interpolation reproduces
// the plan within tolerances at every controller sample; and the checks of a table file.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tables/compiler/plan_signals.hpp"
#include "tables/compiler/table_builder.hpp"
#include "tables/compiler/tolerances.hpp"

namespace cograsp::tables {

// The worst interpolation error per signal and output order, over every sample and robot.
struct InterpolationError {
  std::array<std::array<double, 3>, kSignalsPerRobot> worst{};
  std::array<std::array<double, 3>, kSignalsPerRobot> at_t{};
  bool within(const Tolerances& t, bool contact) const;
  double worst_ratio(const Tolerances& t, bool contact) const;  // max error / tolerance
};

// The firmware reader and interpolator on `table` against the plan's values at every sample.
// Throws std::runtime_error when the reader refuses the table.
InterpolationError measure_interpolation(const std::vector<std::uint8_t>& table, const PlanSignals& signals,
                                         std::uint64_t model_hash);

struct CompileResult {
  std::vector<std::uint8_t> table;
  TableLayout layout;
  InterpolationError error;
  std::size_t candidates_tried = 0;
  std::string report;  // what was chosen and why, for the terminal
};

// Chooses the smallest table within `tol`: a knot at every sample, or knots 1..max_gap samples
// apart placed where the motion needs them, with 0 or 1 extra orders.
CompileResult compile_table(const PlanSignals& signals, const TableIdentity& id, const Tolerances& tol,
                            std::uint32_t max_gap = kMaxKnotGap);

// The whole command: reads DIR, writes DIR/table.bin and DIR/table.cpp atomically.
CompileResult compile_plan_directory(const std::string& dir, const Tolerances& tol,
                                     const std::function<void(const std::string&)>& progress,
                                     std::uint32_t max_gap = kMaxKnotGap);

// `table.cpp`: the same bytes as a const array for the controller image.
std::string table_source(const std::vector<std::uint8_t>& table, const std::string& origin);

struct TableCheck {
  bool passed = false;
  std::string report;   // for the terminal
  nlohmann::json json;  // the same, for --json
};
TableCheck inspect_table(const std::string& file);
// Integrity, and with a plan directory: model and scenario hashes and the interpolation error.
TableCheck verify_table(const std::string& file, const std::string& plan_dir, const Tolerances& tol);

}  // namespace cograsp::tables
