// The CiA 402 master against simulated drive nodes through a real Linux CAN stack (vcan, can-raw):
// run by tests/vm/run_can_vm.sh inside a qemu-x86_64 guest booted from Debian's kernel, on the
// interfaces the guest's init created (vcan0 classic, vcan1 CAN FD). Every node and the master have
// their own raw socket, so every frame goes through the kernel. Prints one PASS or FAIL line per
// check and "E2E PASS" or "E2E FAIL" at the end.
#include <sched.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "firmware/num/fixed_host.hpp"
#include "hal/can/can_drive.hpp"
#include "hal/can/cia402_master.hpp"
#include "hal/can/sim_drive_node.hpp"
#include "hal/can/sim_ft_node.hpp"
#include "hal/can/socketcan_bus.hpp"

namespace {

using namespace cograsp::hal;
using namespace cograsp::hal::can;

int failures = 0;

// A frame the kernel defers to ksoftirqd in a guest on a loaded host arrives a cycle late (see
// KernelRig::settle): events and feedback may be up to this many cycles later than on a bus.
constexpr int kLateCycles = 2;

void check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "PASS" : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

struct KernelRig {
  KernelRig(const std::string& interface, bool fd, std::vector<SimDriveParams> params)
      : master_bus(interface, fd), ft_bus(interface, fd), sensor(20, fd, calibration()) {
    cfg.fd = fd;
    cfg.cycle_us = 2000;  // three drives and a sensor on one bus: a 2 ms cycle (docs/can-bus.md)
    SimFtParams fp;
    fp.node = 20, fp.fd = fd;
    ft = std::make_unique<SimFtNode>(fp);
    for (auto& p : params) {
      p.fd = fd;
      nodes.push_back(std::make_unique<SimDriveNode>(p));
      buses.push_back(std::make_unique<SocketCanBus>(interface, fd));
      ids.push_back(p.node);
    }
    master = std::make_unique<Cia402Master>(master_bus, cfg, ids.data(), static_cast<int>(ids.size()));
    master->attach_sensor(sensor);
    for (std::size_t i = 0; i < ids.size(); ++i)
      drives.push_back(std::make_unique<CanDrive>(*master, static_cast<int>(i)));
  }
  static FtCalibration calibration() {
    FtCalibration c{};
    for (int i = 0; i < 6; ++i)
      c.matrix[i][i] = cograsp::num::to_fixed_as<FtCalibration::Gain>(i < 3 ? 1.0 / 32 : 1e-3);
    return c;
  }
  // As the controller's cycle does it: read every drive and the sensor through the hal interfaces,
  // command the drives, then the master sends.
  void cycle() {
    master->begin_cycle();
    for (std::size_t i = 0; i < drives.size(); ++i) {
      feedback[i] = drives[i]->feedback();
      drives[i]->command(commands[i]);
    }
    ft_sample = sensor.sample();
    master->end_cycle();
    settle();
    for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i]->step(*buses[i], cfg.cycle_us * 1e-6);
    ft->step(ft_bus, cfg.cycle_us * 1e-6);
    settle();
  }
  // vcan hands a sent frame to its receivers in the network softirq. That normally runs before
  // the send returns, but the kernel defers a long softirq burst to the ksoftirqd thread, and in a
  // guest whose host is busy the burst is long in guest time: the frame would then arrive after
  // the receiver's non-blocking read, a cycle late. On a controller the frames are on a bus with
  // its own timing; here the sender gives the kernel thread its turn, so that every frame sent in
  // a cycle is read in it.
  static void settle() { sched_yield(); }
  bool run_until(const std::function<bool()>& done, int max_cycles) {
    for (int n = 0; n < max_cycles; ++n) {
      if (done()) return true;
      cycle();
    }
    return done();
  }
  MasterConfig cfg;
  SocketCanBus master_bus;
  std::vector<std::unique_ptr<SimDriveNode>> nodes;
  std::vector<std::unique_ptr<SocketCanBus>> buses;
  std::vector<std::uint8_t> ids;
  SocketCanBus ft_bus;
  CanFtSensor sensor;
  std::unique_ptr<SimFtNode> ft;
  std::unique_ptr<Cia402Master> master;
  std::vector<std::unique_ptr<CanDrive>> drives;
  DriveCommand<FixedFormats> commands[8]{};
  DriveFeedback<FixedFormats> feedback[8]{};
  FtSample<FixedFormats> ft_sample{};
};

SimDriveParams node(std::uint8_t id) {
  SimDriveParams p;
  p.node = id;
  return p;
}

void scenario(const std::string& interface, bool fd) {
  const std::string on = " (" + interface + (fd ? ", CAN FD)" : ", classic CAN)");
  const std::string late = std::to_string(1 + kLateCycles) + " cycles";
  KernelRig r(interface, fd, {node(1), node(2), node(3)});
  check(r.run_until([&] { return r.master->state() == MasterState::operational; }, 2000),
        "boot-up and configuration" + on);
  bool modes = true;
  for (auto& n : r.nodes) modes = modes && n->mode_of_operation() == 10;
  check(modes, "every drive in cyclic synchronous torque mode" + on);
  for (int i = 0; i < 3; ++i)
    r.commands[i] = {true, false, cograsp::num::to_fixed_as<FixedFormats::MotorTorque>(0.25 * (i + 1))};
  check(r.run_until(
            [&] {
              bool all = true;
              for (int i = 0; i < 3; ++i) all = all && r.master->feedback(i).status == DriveStatus::enabled;
              return all;
            },
            20),
        "enable" + on);
  for (int n = 0; n < 200; ++n) r.cycle();
  bool torque = true, feedback = true;
  std::string ages;
  for (int i = 0; i < 3; ++i) {
    torque = torque && std::abs(r.nodes[i]->applied_torque_N_m() - 0.25 * (i + 1)) < 1e-9;
    // The feedback's age in cycles: two on a bus (sent in one cycle's SYNC, read in the next), a
    // whole number of cycles more if frames were late.
    const double travel = r.nodes[i]->motor_velocity_rad_s() * r.cfg.cycle_us * 1e-6;
    const double lag = r.nodes[i]->motor_angle_rad() - cograsp::num::to_double(r.master->feedback(i).position);
    const double age = lag / travel;
    const long whole = std::lround(age);
    ages.append(" ").append(std::to_string(age).substr(0, 5));
    feedback = feedback && r.master->feedback(i).fresh && whole >= 2 && whole <= 2 + kLateCycles &&
               std::abs(lag - whole * travel) < 0.01 * travel + 1e-4;
  }
  check(torque, "torque commands reach the drives" + on);
  // Appended piece by piece: GCC 12 reports a false -Wrestrict for chained string operator+.
  std::string what = "position and velocity feedback every cycle, 2 to ";
  what.append(std::to_string(2 + kLateCycles)).append(" cycles old (were").append(ages).append(")").append(on);
  check(feedback, what);
  r.ft->wrench[0] = 95.0, r.ft->wrench[5] = -0.75;
  const std::uint32_t before = r.ft_sample.counter;
  for (int n = 0; n < 5; ++n) r.cycle();
  check(r.ft_sample.counter == before + 5 && std::abs(cograsp::num::to_double(r.ft_sample.force.x) - 95.0) < 1.0 / 64 &&
            std::abs(cograsp::num::to_double(r.ft_sample.moment.z) + 0.75) < 1e-3,
        "F/T sensor samples every cycle, calibrated" + on);
  r.commands[0].quick_stop = true;
  check(r.run_until([&] { return r.master->feedback(0).status == DriveStatus::quick_stopped; }, 10), "quick stop" + on);
  r.nodes[1]->inject_fault(0x2310);
  check(r.run_until([&] { return r.master->fault().fault == MasterFault::emergency; }, 10) &&
            r.master->fault().code == 0x2310 && r.master->feedback(1).status == DriveStatus::fault,
        "EMCY reported as the drive's fault" + on);

  KernelRig h(interface, fd, {node(4)});
  h.run_until([&] { return h.master->state() == MasterState::operational; }, 2000);
  h.nodes[0]->stop_heartbeat();
  check(h.run_until([&] { return h.master->fault().fault == MasterFault::heartbeat_lost; }, 1000),
        "heartbeat loss" + on);

  KernelRig m(interface, fd, {node(5)});
  m.run_until([&] { return m.master->state() == MasterState::operational; }, 2000);
  SocketCanBus intruder(interface, fd);
  Frame bad = fd ? tpdo_fd_frame(5, {}) : tpdo1_frame(5, {});
  bad.length = fd ? 8 : 5;
  intruder.send(bad);
  check(m.run_until([&] { return m.master->fault().fault == MasterFault::bad_frame; }, 1 + kLateCycles),
        std::string("a TPDO with the wrong DLC is a fault within ").append(late).append(on));
  KernelRig u(interface, fd, {node(6)});
  u.run_until([&] { return u.master->state() == MasterState::operational; }, 2000);
  Frame foreign;
  foreign.id = 0x321, foreign.length = 8;
  intruder.send(foreign);
  check(u.run_until([&] { return u.master->fault().fault == MasterFault::unexpected_frame; }, 1 + kLateCycles),
        std::string("an unknown COB-ID is a fault within ").append(late).append(on));

  SimDriveParams faulty = node(7);
  faulty.boot_in_fault = true;
  KernelRig b(interface, fd, {faulty});
  b.run_until([&] { return b.master->state() == MasterState::operational; }, 2000);
  b.commands[0] = {true, false, {}};
  check(b.run_until([&] { return b.master->feedback(0).status == DriveStatus::enabled; }, 20),
        "a drive booting in fault is reset and enabled" + on);
}

// Against nodes of another process (`cograsp can-sim` on vcan2, started by the guest's init): the
// master paced in real time (2 ms cycles: two drives and a sensor on classic CAN), as on a controller.
void external(const std::string& interface) {
  SocketCanBus bus(interface, false);
  MasterConfig cfg;
  cfg.cycle_us = 2000;
  // Two processes on one emulated CPU: the other may not run for a while when the host is busy.
  // Timeouts of seconds, not the defaults of a controller with a CPU of its own.
  cfg.heartbeat_timeout_cycles = 2500, cfg.sdo_timeout_cycles = 1000, cfg.boot_timeout_cycles = 2500;
  const std::uint8_t ids[] = {11, 12};
  Cia402Master master(bus, cfg, ids, 2);
  CanFtSensor sensor(21, false, KernelRig::calibration());
  master.attach_sensor(sensor);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  bool enabled = false, moving = false;
  for (int n = 0; n < 15000 && !moving; ++n) {
    master.begin_cycle();
    for (int i = 0; i < 2; ++i)
      master.command(i, {true, false, cograsp::num::to_fixed_as<FixedFormats::MotorTorque>(0.5)});
    enabled = enabled ||
              (master.feedback(0).status == DriveStatus::enabled && master.feedback(1).status == DriveStatus::enabled);
    moving = enabled && cograsp::num::to_double(master.feedback(0).velocity) > 1.0 && sensor.sample().counter > 10;
    master.end_cycle();
    next.tv_nsec += static_cast<long>(cfg.cycle_us) * 1000;
    if (next.tv_nsec >= 1000000000L) next.tv_nsec -= 1000000000L, ++next.tv_sec;
    // Behind schedule (the guest was not scheduled): start again from now instead of running the
    // missed cycles back to back, which would count timeouts against a process that could not run.
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec > next.tv_sec || (now.tv_sec == next.tv_sec && now.tv_nsec > next.tv_nsec)) next = now;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  check(master.fault().fault == MasterFault::none && moving,
        "against cograsp can-sim in another process, paced at 2 ms (" + interface +
            "): " + describe(master.fault().fault));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc > 1) {
      external(argv[1]);
    } else {
      scenario("vcan0", false);
      scenario("vcan1", true);
    }
  } catch (const std::exception& e) {
    std::printf("FAIL %s\n", e.what());
    ++failures;
  }
  std::printf("E2E %s (%d failed)\n", failures == 0 ? "PASS" : "FAIL", failures);
  return failures == 0 ? 0 : 1;
}
