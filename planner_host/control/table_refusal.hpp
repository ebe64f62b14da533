// Why the controller refuses a table, in words: the reason and, for a value outside the
// controller's envelope, the signal, robot, joint (or component), sample and time.
#pragma once

#include <string>

#include "tables/reader/table_envelope.hpp"

namespace cograsp::control_setup {

std::string describe_table_refusal(tables::TableError error, const tables::TableFinding& where,
                                   std::uint32_t period_us);

}  // namespace cograsp::control_setup
