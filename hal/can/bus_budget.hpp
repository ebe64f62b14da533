// The bus-time budget of a whole assignment of drives and sensors to buses, for
// `cograsp bus-budget` (host side of bus_time.hpp).
#pragma once

#include <string>
#include <vector>

#include "hal/can/bus_time.hpp"

namespace cograsp::hal::can {

struct BusAssignment {
  std::string name;
  BusSpec spec;
};

struct BusLoad {
  std::string name;
  int frames = 0;          // per cycle, heartbeats included
  double time_s = 0;       // worst-case bus time per cycle
  double utilisation = 0;  // of the cycle
  bool fits = false;       // time_s <= (1 - margin) * cycle
};

struct BusBudget {
  double cycle_s = 0, margin = 0;
  std::vector<BusLoad> buses;
  bool fits = false;            // every bus fits
  double shortest_cycle_s = 0;  // the shortest cycle at which every bus fits with the margin
};

BusBudget bus_budget(const std::vector<BusAssignment>& buses, double cycle_s, double margin);

}  // namespace cograsp::hal::can
