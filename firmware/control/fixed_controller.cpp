#include "firmware/control/fixed_controller.hpp"

#include "firmware/num/fixed_math.hpp"

namespace cograsp::control {

template class Controller<FixedControl, tables::TableInterpolator>;

// All state is static and its size known at compile time; this is what one controller costs.
static_assert(sizeof(FixedController) <= 4 * 1024, "the controller's state grew beyond 4 KiB");

tables::TableEnvelope table_envelope(const FixedControllerConfig& config) {
  tables::TableEnvelope e{};
  for (int r = 0; r < kRobots; ++r)
    for (int j = 0; j < kJoints; ++j) {
      const RobotConfig<FixedControl>& c = config.robots[r];
      e.joints[r][j] = {c.q_min[j].raw, c.q_max[j].raw, c.qd_max[j].raw, c.qdd_max[j].raw,
                        c.gear_deflection_max[j].raw};
      e.tools[r] = {c.tool_reach.raw, c.tool_speed_max.raw, c.tool_acceleration_max.raw, c.tool_angular_speed_max.raw,
                    c.tool_angular_acceleration_max.raw};
    }
  e.normal_force_min = config.supervisor.planned_force_min.raw;
  e.normal_force_max = config.supervisor.planned_force_max.raw;
  e.penetration_offset_max = config.grasp_force.correction_max.raw;
  return e;
}

tables::TableError open_table(const FixedControllerConfig& config, const std::uint8_t* table, std::size_t size,
                              tables::TableView& view, tables::TableFinding* where) {
  tables::TableError e = view.open(table, size, {kRobots, true, config.period_us, config.model_hash});
  if (e != tables::TableError::ok) return e;
  tables::TableFinding finding;
  e = tables::check_table_values(view, table_envelope(config), finding);
  if (e != tables::TableError::ok) {
    view.close();
    if (where != nullptr) *where = finding;
  }
  return e;
}

}  // namespace cograsp::control
