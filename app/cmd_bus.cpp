// `cograsp bus check CONFIG` and `cograsp bus up CONFIG --interface IF [--enable]`: a bus file and
// its EDS files checked, then the bus brought up for real: NMT reset, boot-up, each drive's identity
// and configuration (CiA 301/402, hal/can/drive_configuration.hpp), a line per node with what it
// found; with --enable the drives to operation enabled at zero torque, held until Ctrl-C or
// --duration. Every way out (Ctrl-C, a fault, the end) goes through quick stop and NMT stop. Every
// frame goes to a candump -L log, for can-utils' canplayer and a support case.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "app/bus_description.hpp"
#include "app/commands.hpp"
#include "app/real_time_pace.hpp"
#include "hal/can/candump_log.hpp"
#include "hal/can/sdo_abort.hpp"
#include "hal/can/socketcan_bus.hpp"
#include "planner_host/io/input_error.hpp"

namespace cograsp::cli {
namespace {

volatile std::sig_atomic_t interrupted = 0;

std::string fault_text(const hal::can::MasterFaultRecord& f, const BusDescription& bus) {
  std::string who = "the bus";
  for (const BusNode& d : bus.drives)
    if (d.setup.node == f.node) who = "node " + d.name + " (id " + std::to_string(f.node) + ")";
  for (const BusFtSensor& s : bus.ft_sensors)
    if (s.node == f.node) who = "F/T sensor " + s.name + " (id " + std::to_string(f.node) + ")";
  char detail[200] = "";
  if (f.fault == hal::can::MasterFault::sdo_failed)
    std::snprintf(detail, sizeof detail, ": 0x%04X:%02X, abort 0x%08X (%s)", f.index, f.subindex, f.code,
                  hal::can::sdo::abort_name(f.code));
  else if (f.fault == hal::can::MasterFault::bad_drive_value)
    std::snprintf(detail, sizeof detail, ": 0x%04X:%02X reads 0x%X", f.index, f.subindex, f.code);
  else if (f.fault == hal::can::MasterFault::emergency)
    std::snprintf(detail, sizeof detail, ": error code 0x%04X", f.code);
  std::string text = who;
  return text.append(": ").append(hal::can::describe(f.fault)).append(detail);
}

void print_nodes(const hal::can::Cia402Master& m, const BusDescription& bus) {
  for (std::size_t i = 0; i < bus.drives.size(); ++i) {
    const hal::can::DriveIdentity& id = m.identity(static_cast<int>(i));
    std::printf(
        "bus: %s (node %d): vendor 0x%08X, product 0x%08X, revision 0x%08X, serial %u; rated torque %u mN m, "
        "%u increments per turn; configured (%s)\n",
        bus.drives[i].name.c_str(), bus.drives[i].setup.node, id.vendor, id.product, id.revision, id.serial,
        m.rated_torque_mNm(static_cast<int>(i)), m.counts_per_rev(static_cast<int>(i)),
        bus.drives[i].eds.product_name.empty() ? bus.drives[i].eds.file.c_str()
                                               : bus.drives[i].eds.product_name.c_str());
  }
  for (const BusFtSensor& s : bus.ft_sensors)
    std::printf("bus: %s (node %d): F/T sensor, started\n", s.name.c_str(), s.node);
}

struct UpOptions {
  std::string config, interface, log;
  bool enable = false;
  double duration = 0, timeout = 10;
};

// The bus brought up, held and brought down; the exit code.
int bus_up(const UpOptions& o) {
  const BusDescription bus = read_bus_description(o.config);
  check_against_eds(bus);
  std::unique_ptr<hal::can::SocketCanBus> socket;
  try {
    socket = std::make_unique<hal::can::SocketCanBus>(o.interface, bus.master.fd);
  } catch (const std::runtime_error& e) {
    throw io::InputError(std::string("--interface ") + o.interface + ": " + e.what());
  }
  std::FILE* log = o.log.empty() ? nullptr : std::fopen(o.log.c_str(), "w");
  if (!o.log.empty() && !log) throw io::input_error("--log", 0, "", o.log + ": cannot be written");
  hal::can::LoggedBus logged(*socket, log, o.interface);
  std::vector<std::uint8_t> ids;
  std::vector<hal::can::NodeSetup> setups;
  for (const BusNode& d : bus.drives) ids.push_back(d.setup.node), setups.push_back(d.setup);
  hal::can::Cia402Master master(logged, bus.master, ids.data(), static_cast<int>(ids.size()), setups.data());
  std::vector<std::unique_ptr<hal::can::CanFtSensor>> sensors;
  for (const BusFtSensor& s : bus.ft_sensors) {
    sensors.push_back(std::make_unique<hal::can::CanFtSensor>(s.node, bus.master.fd, hal::can::FtCalibration{}));
    master.attach_sensor(*sensors.back());
  }
  std::signal(SIGINT, [](int) { interrupted = 1; });
  std::signal(SIGTERM, [](int) { interrupted = 1; });
  RealTimePace pace(bus.master.cycle_us);
  const double cycle_s = bus.master.cycle_us * 1e-6;
  const auto cycle = [&](bool enable, bool quick_stop) {
    master.begin_cycle();
    for (std::size_t i = 0; i < ids.size(); ++i) master.command(static_cast<int>(i), {enable, quick_stop, {}});
    master.end_cycle();
    pace.wait();
  };
  std::printf("bus: %s on %s: %zu drive(s), %zu F/T sensor(s), cycle %u us%s\n", o.config.c_str(), o.interface.c_str(),
              bus.drives.size(), bus.ft_sensors.size(), bus.master.cycle_us, bus.master.fd ? ", CAN FD" : "");
  int code = 0;
  long n = 0;
  for (; !interrupted && master.state() != hal::can::MasterState::operational; ++n) {
    if (master.state() == hal::can::MasterState::failed || n * cycle_s > o.timeout) break;
    cycle(false, false);
  }
  if (master.state() == hal::can::MasterState::operational) {
    print_nodes(master, bus);
    const long hold = static_cast<long>(o.duration / cycle_s), patience = static_cast<long>(o.timeout / cycle_s);
    bool all_enabled = false, ever_enabled = false;
    for (long k = 0; o.enable && !interrupted && (o.duration <= 0 || k < hold); ++k) {
      cycle(true, false);
      if (master.fault().fault != hal::can::MasterFault::none) break;
      bool enabled = true;
      for (std::size_t i = 0; i < ids.size(); ++i)
        enabled = enabled && master.feedback(static_cast<int>(i)).status == hal::DriveStatus::enabled;
      if (enabled && !all_enabled) std::printf("bus: every drive in operation enabled, zero torque; holding\n");
      all_enabled = enabled, ever_enabled = ever_enabled || enabled;
      if (!ever_enabled && k >= patience) {  // a drive that will not enable is a failed bring-up
        for (std::size_t i = 0; i < ids.size(); ++i)
          if (master.feedback(static_cast<int>(i)).status != hal::DriveStatus::enabled)
            std::fprintf(stderr, "cograsp bus up: %s (node %d) is not in operation enabled after %.6g s (--timeout)\n",
                         bus.drives[i].name.c_str(), bus.drives[i].setup.node, o.timeout);
        code = 1;
        break;
      }
    }
    if (o.enable && !interrupted && !ever_enabled && code == 0 && master.fault().fault == hal::can::MasterFault::none) {
      std::fprintf(stderr, "cograsp bus up: the drives did not all reach operation enabled in %.6g s (--duration)\n",
                   o.duration);
      code = 1;
    }
  }
  if (master.fault().fault != hal::can::MasterFault::none) {
    std::fprintf(stderr, "cograsp bus up: %s\n", fault_text(master.fault(), bus).c_str());
    code = 1;
  } else if (master.state() != hal::can::MasterState::operational && !interrupted) {
    std::fprintf(stderr, "cograsp bus up: not operational after %.6g s (--timeout)\n", o.timeout);
    code = 1;
  }
  // Down: quick stop while the drives still listen, then NMT stop for every node.
  for (int k = 0; k < 50 && master.state() == hal::can::MasterState::operational; ++k) cycle(false, true);
  logged.send(hal::can::nmt_frame(hal::can::NmtCommand::stop, 0));
  std::printf("bus: quick stop, NMT stop%s\n", interrupted ? " (interrupted)" : "");
  if (log) std::fclose(log), std::printf("bus: %ld frames -> %s\n", logged.frames(), o.log.c_str());
  return code;
}

}  // namespace

void add_bus_command(CLI::App& app, Commands& commands) {
  CLI::App* bus = app.add_subcommand("bus", "A CANopen bus from its bus file and EDS files: check it, bring it up");
  bus->require_subcommand(1);
  auto o = std::make_shared<UpOptions>();
  CLI::App* check = bus->add_subcommand("check", "Read a bus file and its EDS files, check every node's configuration");
  check->add_option("CONFIG", o->config, "Bus file (YAML)")->required();
  check->callback([&commands, o] {
    commands.action = [o] {
      const BusDescription b = read_bus_description(o->config);
      check_against_eds(b);
      std::printf("bus: %s: %zu drive(s), %zu F/T sensor(s); every configuration step is in its EDS\n",
                  o->config.c_str(), b.drives.size(), b.ft_sensors.size());
      // The budget the master holds the bus to before it sends anything (cograsp bus-budget for more).
      const hal::can::MasterConfig& m = b.master;
      const hal::can::BusSpec spec{m.fd ? hal::can::BusKind::fd : hal::can::BusKind::classic, m.nominal_bit_rate,
                                   m.data_bit_rate, static_cast<int>(b.drives.size()),
                                   static_cast<int>(b.ft_sensors.size())};
      const bool fits = hal::can::fits_cycle(spec, m.cycle_us, m.margin_permille);
      std::printf("bus: worst-case %.1f us of the %u us cycle, %u %% kept free: %s\n",
                  hal::can::cycle_traffic(spec).time_ns * 1e-3, m.cycle_us, m.margin_permille / 10,
                  fits ? "fits" : "does not fit (the master would refuse it)");
      return fits ? 0 : 1;
    };
  });
  CLI::App* up = bus->add_subcommand("up", "Bring the bus up: reset, boot-up, identity, configuration; --enable holds");
  up->add_option("CONFIG", o->config, "Bus file (YAML)")->required();
  up->add_option("--interface", o->interface, "CAN interface, e.g. can0 or vcan0")->required();
  up->add_flag("--enable", o->enable, "Bring the drives to operation enabled at zero torque and hold them");
  up->add_option("--duration", o->duration, "With --enable: seconds to hold (default: until Ctrl-C)")
      ->check(non_negative());
  up->add_option("--timeout", o->timeout, "Seconds the bus may take to become operational")
      ->capture_default_str()
      ->check(positive());
  up->add_option("--log", o->log, "Log of every frame in candump -L format (canplayer replays it)");
  up->callback([&commands, o] { commands.action = [o] { return bus_up(*o); }; });
}

}  // namespace cograsp::cli
