// The controller of the image: FixedControl over the table interpolator, compiled once
// (fixed_controller.cpp) so that the image, the host tests and the SIL bench link the same code.
#pragma once

#include "firmware/control/controller.hpp"
#include "tables/reader/table_interpolator.hpp"

namespace cograsp::control {

using FixedController = Controller<FixedControl, tables::TableInterpolator>;
using FixedControllerConfig = ControllerConfig<FixedControl>;
using FixedCycleInputs = CycleInputs<FixedControl>;
using FixedCycleOutputs = CycleOutputs<FixedControl>;

// Checks the table in place against the controller's configuration (robots, contact signals,
// period, model hash), then boots the controller with the result. The view must outlive both.
tables::TableError open_table(const FixedControllerConfig& config, const std::uint8_t* table, std::size_t size,
                              tables::TableView& view);

extern template class Controller<FixedControl, tables::TableInterpolator>;

}  // namespace cograsp::control
