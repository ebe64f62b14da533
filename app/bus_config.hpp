// The bus configuration file of `cograsp bus-budget` (YAML: cycle_us, margin, buses with their
// kind, bit rates and device counts), read and checked; errors name the file, line and key.
#pragma once

#include <string>
#include <vector>

#include "hal/can/bus_budget.hpp"

namespace cograsp::cli {

struct BusConfig {
  double cycle_s = 400e-6, margin = 0.2;
  std::vector<hal::can::BusAssignment> buses;
};

BusConfig read_bus_config(const std::string& file);  // throws io::InputError

}  // namespace cograsp::cli
