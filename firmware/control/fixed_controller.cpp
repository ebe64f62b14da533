#include "firmware/control/fixed_controller.hpp"

#include "firmware/num/fixed_math.hpp"

namespace cograsp::control {

template class Controller<FixedControl, tables::TableInterpolator>;

// All state is static and its size known at compile time; this is what one controller costs.
static_assert(sizeof(FixedController) <= 4 * 1024, "the controller's state grew beyond 4 KiB");

tables::TableError open_table(const FixedControllerConfig& config, const std::uint8_t* table, std::size_t size,
                              tables::TableView& view) {
  return view.open(table, size, {kRobots, true, config.period_us, config.model_hash});
}

}  // namespace cograsp::control
