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

#include "hal/can/bus_budget.hpp"
#include "planner_host/cli/commands.hpp"
#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/planner/plan.hpp"

namespace cograsp::cli {
namespace {

struct BusConfig {
  double cycle_s = 400e-6, margin = 0.2;
  std::vector<hal::can::BusAssignment> buses;
};

BusConfig read_bus_config(const std::string& file) {
  const io::YamlNode root = io::YamlNode::load_file(file);
  root.expect_keys({"cycle_us", "margin", "buses"});
  BusConfig c;
  c.cycle_s = root["cycle_us"].as_double() * 1e-6;
  if (!(c.cycle_s > 0)) throw root["cycle_us"].error("must be a positive number of microseconds");
  if (root.has("margin")) {
    c.margin = root["margin"].as_double();
    if (!(c.margin >= 0 && c.margin < 1)) throw root["margin"].error("must be a fraction in [0, 1)");
  }
  const io::YamlNode buses = root["buses"];
  buses.expect_sequence(1);
  for (std::size_t i = 0; i < buses.size(); ++i) {
    const io::YamlNode b = buses.at(i);
    b.expect_keys({"name", "kind", "bit_rate", "data_bit_rate", "drives", "ft_sensors"});
    hal::can::BusAssignment bus;
    bus.name = b["name"].as_string();
    const std::string kind = b["kind"].as_string();
    if (kind != "classic" && kind != "fd") throw b["kind"].error("must be classic or fd, not '" + kind + "'");
    bus.spec.kind = kind == "fd" ? hal::can::BusKind::fd : hal::can::BusKind::classic;
    const double rate = b["bit_rate"].as_double();
    if (!(rate > 0 && rate <= 1e6)) throw b["bit_rate"].error("must be a bit rate in (0, 1000000] bit/s");
    double data_rate = rate;
    if (b.has("data_bit_rate")) {
      if (bus.spec.kind != hal::can::BusKind::fd)
        throw b["data_bit_rate"].error("only a CAN FD bus has a data bit rate");
      data_rate = b["data_bit_rate"].as_double();
      if (!(data_rate >= rate && data_rate <= 8e6))
        throw b["data_bit_rate"].error("must be between the bit rate and 8000000 bit/s");
    }
    bus.spec.nominal_bit_rate = static_cast<std::uint32_t>(rate);
    bus.spec.data_bit_rate = static_cast<std::uint32_t>(data_rate);
    if (bus.spec.nominal_bit_rate != rate || bus.spec.data_bit_rate != data_rate)
      throw b.error("bit rates must be whole bits per second");
    bus.spec.drives = b.has("drives") ? b["drives"].as_int() : 0;
    bus.spec.ft_sensors = b.has("ft_sensors") ? b["ft_sensors"].as_int() : 0;
    if (bus.spec.drives < 0 || bus.spec.ft_sensors < 0) throw b.error("device counts cannot be negative");
    if (bus.spec.drives + bus.spec.ft_sensors > 127) throw b.error("a CANopen bus has at most 127 nodes");
    c.buses.push_back(bus);
  }
  return c;
}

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

// The fewest buses of one kind and rate that carry 12 drives and 2 F/T sensors in the cycle: drives
// dealt round-robin, the sensors on the last buses (the ones with fewest drives).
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
    int needed = 0;
    double worst = 0;
    for (int n = 1; n <= 14 && needed == 0; ++n) {
      std::vector<hal::can::BusAssignment> buses(static_cast<std::size_t>(n));
      for (int d = 0; d < 12; ++d) ++buses[static_cast<std::size_t>(d % n)].spec.drives;
      for (int s = 0; s < 2; ++s) ++buses[static_cast<std::size_t>(n - 1 - s % n)].spec.ft_sensors;
      for (auto& b : buses) b.spec.kind = k.kind, b.spec.nominal_bit_rate = k.rate, b.spec.data_bit_rate = k.data_rate;
      const hal::can::BusBudget budget = hal::can::bus_budget(buses, cycle_s, margin);
      if (budget.fits) needed = n, worst = budget.shortest_cycle_s;
    }
    if (needed)
      std::printf("  %-20s %2d buses (shortest cycle then %.1f us)\n", k.name, needed, worst * 1e6);
    else
      std::printf("  %-20s does not fit on up to 14 buses\n", k.name);
  }
}

}  // namespace

void add_bus_budget_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string config, json;
    bool explore = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "bus-budget", "Worst-case CAN bus time per controller cycle for drives and F/T sensors assigned to buses");
  cmd->add_option("CONFIG", o->config, "Bus configuration (YAML: cycle_us, margin, buses)")->required();
  cmd->add_option("--json", o->json, "Also write the figures to this JSON file");
  cmd->add_flag("--explore", o->explore,
                "Also show how many buses of each kind the paper's 12 drives and 2 sensors need at this cycle");
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const BusConfig c = read_bus_config(o->config);
      const hal::can::BusBudget b = hal::can::bus_budget(c.buses, c.cycle_s, c.margin);
      print(b);
      if (o->explore) explore(c.cycle_s, c.margin);
      if (!o->json.empty()) planner::write_file_atomically(o->json, to_json(b).dump(2) + "\n");
      return b.fits ? 0 : 1;
    };
  });
}

}  // namespace cograsp::cli
