// `cograsp can-sim`: simulated CiA 402 drive nodes and F/T sensor nodes on real CAN interfaces
// (SocketCAN), speaking the frames a real master expects, until stopped or for a given time. For a
// master, `candump` or a PLC to talk to when no drive is at hand.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/real_time_pace.hpp"
#include "hal/can/sim_drive_node.hpp"
#include "hal/can/sim_ft_node.hpp"
#include "hal/can/socketcan_bus.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::cli {
namespace {

volatile std::sig_atomic_t stop_requested = 0;

std::vector<int> node_list(const std::string& option, const std::string& text) {
  std::vector<int> ids;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const int id = std::stoi(item, &used);
      if (used != item.size() || id < 1 || id > 127) throw std::invalid_argument(item);
      ids.push_back(id);
    } catch (const std::exception&) {
      throw io::input_error(option, 0, "", "'" + item + "' is not a CANopen node id (1..127)");
    }
  }
  return ids;
}

// One node per id on a bus: drives and sensors share the CANopen node-id space.
void require_distinct_nodes(const std::vector<int>& drives, const std::vector<int>& sensors) {
  bool seen[128] = {};
  for (const auto& [option, ids] : {std::pair{"--drives", &drives}, std::pair{"--ft", &sensors}})
    for (const int id : *ids) {
      if (seen[id])
        throw io::input_error(option, 0, "", "node id " + std::to_string(id) + " is given twice (one node per id)");
      seen[id] = true;
    }
}

}  // namespace

void add_can_sim_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string interface, drives, sensors;
    bool fd = false;
    double duration = 0;
    unsigned cycle_us = 400;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("can-sim", "Simulated CiA 402 drives and F/T sensors on a SocketCAN interface");
  cmd->add_option("--interface", o->interface, "CAN interface, e.g. can0 or vcan0")->required();
  cmd->add_option("--drives", o->drives, "Drive node ids, comma-separated (e.g. 1,2,3,4,5,6)");
  cmd->add_option("--ft", o->sensors, "F/T sensor node ids, comma-separated");
  cmd->add_flag("--fd", o->fd, "CAN FD frames (the interface must have MTU 72)");
  cmd->add_option("--duration", o->duration, "Seconds to run (default: until interrupted)")->check(non_negative());
  cmd->add_option("--cycle-us", o->cycle_us, "Node step period, microseconds")->check(CLI::Range(100u, 100000u));
  cmd->callback([&commands, o] {
    commands.action = [o] {
      const std::vector<int> drive_ids = node_list("--drives", o->drives), ft_ids = node_list("--ft", o->sensors);
      if (drive_ids.empty() && ft_ids.empty()) throw io::InputError("--drives, --ft: no node to simulate");
      require_distinct_nodes(drive_ids, ft_ids);
      std::vector<std::unique_ptr<hal::can::SimDriveNode>> drives;
      std::vector<std::unique_ptr<hal::can::SimFtNode>> sensors;
      std::vector<std::unique_ptr<hal::can::SocketCanBus>> buses;  // one socket per node, as separate devices
      try {
        for (int id : drive_ids) {
          hal::can::SimDriveParams p;
          p.node = static_cast<std::uint8_t>(id), p.fd = o->fd;
          drives.push_back(std::make_unique<hal::can::SimDriveNode>(p));
          buses.push_back(std::make_unique<hal::can::SocketCanBus>(o->interface, o->fd));
        }
        for (int id : ft_ids) {
          hal::can::SimFtParams p;
          p.node = static_cast<std::uint8_t>(id), p.fd = o->fd;
          sensors.push_back(std::make_unique<hal::can::SimFtNode>(p));
          buses.push_back(std::make_unique<hal::can::SocketCanBus>(o->interface, o->fd));
        }
      } catch (const std::runtime_error& e) {
        throw io::InputError(std::string("--interface ") + o->interface + ": " + e.what());
      }
      std::signal(SIGINT, [](int) { stop_requested = 1; });
      std::signal(SIGTERM, [](int) { stop_requested = 1; });
      std::cerr << "can-sim: " << drives.size() << " drive(s), " << sensors.size() << " F/T sensor(s) on "
                << o->interface << (o->fd ? " (CAN FD)" : "") << "\n";
      const double dt = o->cycle_us * 1e-6;
      RealTimePace pace(o->cycle_us);
      const long steps = o->duration > 0 ? static_cast<long>(o->duration / dt) : -1;
      for (long n = 0; !stop_requested && (steps < 0 || n < steps); ++n) {
        std::size_t b = 0;
        for (auto& d : drives) d->step(*buses[b++], dt);
        for (auto& s : sensors) s->step(*buses[b++], dt);
        pace.wait();
      }
      std::cerr << "can-sim: stopped\n";
      return 0;
    };
  });
}

}  // namespace cograsp::cli
