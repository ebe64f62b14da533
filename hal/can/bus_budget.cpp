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

FewestBuses fewest_buses(BusKind kind, std::uint32_t bit_rate, std::uint32_t data_bit_rate, int drives, int ft_sensors,
                         double cycle_s, double margin, int max_buses) {
  for (int n = 1; n <= max_buses; ++n) {
    std::vector<BusAssignment> buses(static_cast<std::size_t>(n));
    for (int d = 0; d < drives; ++d) ++buses[static_cast<std::size_t>(d % n)].spec.drives;
    for (int s = 0; s < ft_sensors; ++s) ++buses[static_cast<std::size_t>(n - 1 - s % n)].spec.ft_sensors;
    for (auto& b : buses) b.spec.kind = kind, b.spec.nominal_bit_rate = bit_rate, b.spec.data_bit_rate = data_bit_rate;
    const BusBudget budget = bus_budget(buses, cycle_s, margin);
    if (budget.fits) return {n, budget.shortest_cycle_s};
  }
  return {};
}

}  // namespace cograsp::hal::can
