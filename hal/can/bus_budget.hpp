// The bus-time budget of a whole assignment of drives and sensors to buses, for
// `cograsp bus-budget` (host side of bus_time.hpp).
#pragma once

#include <cstdint>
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

// The fewest buses of one kind and rate (at most `max_buses`) that carry `drives` drives and
// `ft_sensors` F/T sensors in the cycle: drives dealt round-robin, the sensors on the last buses
// (those with fewest drives). buses = 0 when none fits.
struct FewestBuses {
  int buses = 0;
  double shortest_cycle_s = 0;  // of that assignment
};
FewestBuses fewest_buses(BusKind kind, std::uint32_t bit_rate, std::uint32_t data_bit_rate, int drives, int ft_sensors,
                         double cycle_s, double margin, int max_buses);

}  // namespace cograsp::hal::can
