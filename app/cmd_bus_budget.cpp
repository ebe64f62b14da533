// `cograsp bus-budget CONFIG`: the worst-case CAN bus time of one controller cycle for an assignment
// of drives and F/T sensors to buses (hal/can/bus_time.hpp, bus_budget.hpp), whether the cycle fits with the stated
// margin, and the shortest cycle that does. `--explore` shows, for the paper's two robots (12
// drives, 2 F/T sensors), how many buses of each kind and rate they need at a given cycle.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bus_config.hpp"
#include "app/commands.hpp"
#include "hal/can/bus_budget.hpp"
#include "planner_host/io/files.hpp"
#include "planner_host/io/finite_json.hpp"

namespace cograsp::cli {
namespace {

nlohmann::json to_json(const hal::can::BusBudget& b) {
  nlohmann::json buses = nlohmann::json::array();
  for (const auto& l : b.buses)
    buses.push_back({{"name", l.name},
                     {"frames", l.frames},
                     {"time_us", l.time_s * 1e6},
                     {"utilisation", l.utilisation},
                     {"fits", l.fits}});
  return {{"cycle_us", b.cycle_s * 1e6},
          {"margin", b.margin},
          {"fits", b.fits},
          {"shortest_cycle_us", b.shortest_cycle_s * 1e6},
          {"buses", buses}};
}

void print(const hal::can::BusBudget& b) {
  std::printf("%-10s %7s %12s %12s  %s\n", "bus", "frames", "time [us]", "of cycle", "fits");
  for (const auto& l : b.buses)
    std::printf("%-10s %7d %12.1f %11.1f %%  %s\n", l.name.c_str(), l.frames, l.time_s * 1e6, 100 * l.utilisation,
                l.fits ? "yes" : "NO");
  std::printf("cycle %.0f us with %.0f %% margin: %s; shortest cycle that fits: %.1f us\n", b.cycle_s * 1e6,
              100 * b.margin, b.fits ? "fits" : "DOES NOT FIT", b.shortest_cycle_s * 1e6);
}

// How many buses of each kind and rate the paper's 12 drives and 2 F/T sensors need.
void explore(double cycle_s, double margin) {
  struct Kind {
    const char* name;
    hal::can::BusKind kind;
    std::uint32_t rate, data_rate;
  };
  const Kind kinds[] = {{"classic 500 kbit/s", hal::can::BusKind::classic, 500000, 500000},
                        {"classic 1 Mbit/s", hal::can::BusKind::classic, 1000000, 1000000},
                        {"FD 1/2 Mbit/s", hal::can::BusKind::fd, 1000000, 2000000},
                        {"FD 1/5 Mbit/s", hal::can::BusKind::fd, 1000000, 5000000},
                        {"FD 1/8 Mbit/s", hal::can::BusKind::fd, 1000000, 8000000}};
  std::printf("12 CiA 402 drives and 2 F/T sensors at a %.0f us cycle, %.0f %% margin:\n", cycle_s * 1e6, 100 * margin);
  for (const Kind& k : kinds) {
    const hal::can::FewestBuses f = hal::can::fewest_buses(k.kind, k.rate, k.data_rate, 12, 2, cycle_s, margin, 14);
    if (f.buses)
      std::printf("  %-20s %2d buses (shortest cycle then %.1f us)\n", k.name, f.buses, f.shortest_cycle_s * 1e6);
    else
      std::printf("  %-20s does not fit on up to 14 buses\n", k.name);
  }
}

}  // namespace

void add_bus_budget_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string config, json_file;
    bool explore = false, json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "bus-budget", "Worst-case CAN bus time per controller cycle for drives and F/T sensors assigned to buses");
  cmd->add_option("CONFIG", o->config, "Bus configuration (YAML: cycle_us, margin, buses)")->required();
  cmd->add_flag("--json", o->json, "Print the figures as JSON (instead of the table)");
  cmd->add_option("--json-file", o->json_file, "Also write the figures to this JSON file");
  cmd->add_flag("--explore", o->explore,
                "Also show how many buses of each kind the paper's 12 drives and 2 sensors need at this cycle");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const BusConfig c = read_bus_config(o->config);
      const hal::can::BusBudget b = hal::can::bus_budget(c.buses, c.cycle_s, c.margin);
      if (o->json)
        std::cout << io::finite_dump(to_json(b), "the bus budget") << '\n';
      else
        print(b);
      if (o->explore && !o->json) explore(c.cycle_s, c.margin);
      if (!o->json_file.empty()) io::write_file_atomically(o->json_file, io::finite_dump(to_json(b), o->json_file));
      return b.fits ? 0 : 1;
    };
  });
}

}  // namespace cograsp::cli
