// The controller of the image: FixedControl over the table interpolator, compiled once
// (fixed_controller.cpp) so that the image, the host tests and the SIL bench link the same code.
#pragma once

#include "firmware/control/controller.hpp"
#include "tables/reader/table_envelope.hpp"
#include "tables/reader/table_interpolator.hpp"

namespace cograsp::control {

using FixedController = Controller<FixedControl, tables::TableInterpolator>;
using FixedControllerConfig = ControllerConfig<FixedControl>;
using FixedCycleInputs = CycleInputs<FixedControl>;
using FixedCycleOutputs = CycleOutputs<FixedControl>;

// The configuration's joint ranges, velocity and acceleration limits and planned force band, in the
// table's formats.
tables::TableEnvelope table_envelope(const FixedControllerConfig& config);

// Checks the table in place against the controller's configuration (robots, contact signals,
// period, model hash) and every value against table_envelope(config); the caller boots the
// controller with the result. On a value finding the view stays closed and `where` (if given) says
// where. The view must outlive the controller.
tables::TableError open_table(const FixedControllerConfig& config, const std::uint8_t* table, std::size_t size,
                              tables::TableView& view, tables::TableFinding* where = nullptr);

extern template class Controller<FixedControl, tables::TableInterpolator>;

}  // namespace cograsp::control
