#include "hal/can/bus_budget.hpp"

#include <algorithm>

namespace cograsp::hal::can {

BusBudget bus_budget(const std::vector<BusAssignment>& buses, double cycle_s, double margin) {
  BusBudget budget;
  budget.cycle_s = cycle_s, budget.margin = margin, budget.fits = true;
  double longest = 0;
  for (const BusAssignment& bus : buses) {
    const CycleTraffic t = cycle_traffic(bus.spec);
    BusLoad load;
    load.name = bus.name;
    load.frames = t.frames;
    load.time_s = static_cast<double>(t.time_ns) * 1e-9;
    load.utilisation = load.time_s / cycle_s;
    load.fits = load.time_s <= (1 - margin) * cycle_s;
    budget.fits = budget.fits && load.fits;
    longest = std::max(longest, load.time_s);
    budget.buses.push_back(load);
  }
  budget.shortest_cycle_s = longest / (1 - margin);
  return budget;
}

}  // namespace cograsp::hal::can
