#include "planner_host/control/table_refusal.hpp"

#include "planner_host/io/number_text.hpp"

namespace cograsp::control_setup {

std::string describe_table_refusal(tables::TableError error, const tables::TableFinding& where,
                                   std::uint32_t period_us) {
  std::string text = tables::describe(error);
  if (error < tables::TableError::joint_out_of_range) return text;
  const bool joint = where.signal == tables::SignalKind::joint_position;
  text += " (";
  text += tables::signal_name(where.signal);
  text += ", robot " + std::to_string(where.robot + 1);
  text += joint ? ", joint " : ", component ";
  text += std::to_string(where.component + 1);
  text += ", sample " + std::to_string(where.sample);
  text += ", t = " + io::shortest_text(where.sample * (period_us * 1e-6)) + " s)";
  return text;
}

}  // namespace cograsp::control_setup
