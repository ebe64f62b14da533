// The CiA 402 master against simulated drive nodes on an in-memory bus, frame for frame as on a
// real one: boot-up, configuration, enabling, torque commands with feedback, quick stop, and every
// misbehaviour of a drive or the bus ending in its named fault.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "firmware/num/fixed_host.hpp"
#include "hal/can/cia402_master.hpp"
#include "hal/can/memory_bus.hpp"
#include "hal/can/sim_drive_node.hpp"

namespace cograsp::hal::can {
namespace {

using cia402::PowerState;

// A 2 ms cycle: what a classic 1 Mbit/s bus carries for up to three drives with a fifth of it free
// (a 400 µs cycle needs a bus per drive, docs/can-bus.md; the master refuses less).
MasterConfig test_config(bool fd = false) {
  MasterConfig c;
  c.cycle_us = 2000;
  c.fd = fd;
  return c;
}

struct Rig {
  explicit Rig(std::vector<SimDriveParams> params, MasterConfig config = test_config(),
               const std::vector<NodeSetup>& setups = {})
      : cfg(config) {
    master_port = &bus.attach();
    for (auto& p : params) {
      p.fd = config.fd;
      nodes.push_back(std::make_unique<SimDriveNode>(p));
      node_ports.push_back(&bus.attach());
      ids.push_back(p.node);
    }
    master = std::make_unique<Cia402Master>(*master_port, cfg, ids.data(), static_cast<int>(ids.size()),
                                            setups.empty() ? nullptr : setups.data());
  }
  // One controller cycle: the master reads, the commands are set, the master sends, the nodes react.
  void cycle() {
    master->begin_cycle();
    for (std::size_t i = 0; i < nodes.size(); ++i) master->command(static_cast<int>(i), commands[i]);
    master->end_cycle();
    for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i]->step(*node_ports[i], cfg.cycle_us * 1e-6);
  }
  int run_until(const std::function<bool()>& done, int max_cycles) {
    for (int n = 0; n < max_cycles; ++n) {
      if (done()) return n;
      cycle();
    }
    return -1;
  }
  MasterConfig cfg;
  MemoryBus bus;
  MemoryBus::Port* master_port;
  std::vector<std::unique_ptr<SimDriveNode>> nodes;
  std::vector<MemoryBus::Port*> node_ports;
  std::vector<std::uint8_t> ids;
  std::unique_ptr<Cia402Master> master;
  DriveCommand<FixedFormats> commands[8]{};
};

SimDriveParams drive(std::uint8_t node) {
  SimDriveParams p;
  p.node = node;
  return p;
}

bool operational(const Rig& r) {
  return r.master->state() == MasterState::operational;
}

TEST(Cia402Master, BootsConfiguresEnablesAndCommandsTorque) {
  for (bool fd : {false, true}) {
    Rig r({drive(1), drive(2)}, test_config(fd));
    const int boot = r.run_until([&] { return operational(r); }, 500);
    ASSERT_GE(boot, 0) << describe(r.master->fault().fault);
    for (auto& n : r.nodes) EXPECT_EQ(n->mode_of_operation(), 10);
    for (int i = 0; i < 2; ++i) r.commands[i] = {true, false, num::to_fixed_as<FixedFormats::MotorTorque>(0.5)};
    const int enable = r.run_until(
        [&] {
          return r.master->feedback(0).status == DriveStatus::enabled &&
                 r.master->feedback(1).status == DriveStatus::enabled;
        },
        20);
    ASSERT_GE(enable, 0);
    EXPECT_LE(enable, 6);  // shutdown, switch on, enable operation, and the feedback's round trip
    for (int n = 0; n < 100; ++n) r.cycle();
    for (int i = 0; i < 2; ++i) {
      // 0.5 N m of the rated 2 N m is 250 per mille, exactly.
      EXPECT_NEAR(r.nodes[i]->applied_torque_N_m(), 0.5, 1e-12);
      const DriveFeedback<FixedFormats> f = r.master->feedback(i);
      EXPECT_TRUE(f.fresh);
      // Feedback is sampled at the SYNC the master sent at the end of the previous cycle; the motor
      // has moved for two steps since: the difference is two steps' travel, to the encoder's
      // resolution.
      const double step = 2 * M_PI / (1 << 17), travel = r.nodes[i]->motor_velocity_rad_s() * r.cfg.cycle_us * 1e-6;
      EXPECT_NEAR(r.nodes[i]->motor_angle_rad() - num::to_double(f.position), 2 * travel, 0.01 * travel + step);
      EXPECT_GT(num::to_double(f.velocity), 0);
    }
    EXPECT_EQ(r.master->fault().fault, MasterFault::none);
  }
}

TEST(Cia402Master, PolarityAndScalingFromTheBusFile) {
  NodeSetup turned, plain;
  turned.node = 1, turned.polarity = -1, turned.rated_torque_mNm = 1000;  // the drive says 2000
  plain.node = 2;
  Rig r({drive(1), drive(2)}, test_config(), {turned, plain});
  ASSERT_GE(r.run_until([&] { return operational(r); }, 500), 0) << describe(r.master->fault().fault);
  EXPECT_EQ(r.master->rated_torque_mNm(0), 1000u);
  EXPECT_EQ(r.master->rated_torque_mNm(1), 2000u);
  for (int i = 0; i < 2; ++i) r.commands[i] = {true, false, num::to_fixed_as<FixedFormats::MotorTorque>(0.5)};
  for (int n = 0; n < 100; ++n) r.cycle();
  // 0.5 N m of a rated 1 N m is 500 per mille, which the drive turns into 1 N m of its 2, the other way.
  EXPECT_NEAR(r.nodes[0]->applied_torque_N_m(), -1.0, 1e-12);
  EXPECT_NEAR(r.nodes[1]->applied_torque_N_m(), 0.5, 1e-12);
  // The feedback of the turned drive is counted the other way: it moves forward as commanded.
  const double step = 2 * M_PI / (1 << 17);
  const double travel = r.nodes[0]->motor_velocity_rad_s() * r.cfg.cycle_us * 1e-6;
  EXPECT_LT(r.nodes[0]->motor_angle_rad(), 0);
  EXPECT_NEAR(-r.nodes[0]->motor_angle_rad() - num::to_double(r.master->feedback(0).position), -2 * travel,
              0.01 * std::abs(travel) + step);
  EXPECT_GT(num::to_double(r.master->feedback(0).velocity), 0);
}

TEST(Cia402Master, QuickStopAndDisable) {
  Rig r({drive(3)});
  ASSERT_GE(r.run_until([&] { return operational(r); }, 500), 0);
  r.commands[0] = {true, false, num::to_fixed_as<FixedFormats::MotorTorque>(0.2)};
  ASSERT_GE(r.run_until([&] { return r.master->feedback(0).status == DriveStatus::enabled; }, 20), 0);
  r.commands[0].quick_stop = true;
  ASSERT_GE(r.run_until([&] { return r.master->feedback(0).status == DriveStatus::quick_stopped; }, 10), 0);
  EXPECT_EQ(r.nodes[0]->power_state(), PowerState::quick_stop_active);
  r.commands[0] = {false, false, {}};
  ASSERT_GE(r.run_until([&] { return r.master->feedback(0).status == DriveStatus::disabled; }, 10), 0);
  EXPECT_EQ(r.nodes[0]->power_state(), PowerState::switch_on_disabled);
}

TEST(Cia402Master, ADriveBootingInFaultIsResetAndEnabled) {
  SimDriveParams p = drive(4);
  p.boot_in_fault = true;
  Rig r({p});
  ASSERT_GE(r.run_until([&] { return operational(r); }, 500), 0);
  r.commands[0] = {true, false, {}};
  ASSERT_GE(r.run_until([&] { return r.master->feedback(0).status == DriveStatus::enabled; }, 20), 0);
}

TEST(Cia402Master, LateSdoAnswersAreWaitedForAndTooLateOnesFail) {
  SimDriveParams p = drive(5);
  p.sdo_delay_cycles = 20;
  Rig slow({p});
  EXPECT_GE(slow.run_until([&] { return operational(slow); }, 2000), 0);
  p.sdo_delay_cycles = 400;  // beyond the 250-cycle timeout
  Rig late({p});
  late.run_until([&] { return late.master->state() == MasterState::failed; }, 2000);
  EXPECT_EQ(late.master->fault().fault, MasterFault::sdo_failed);
  EXPECT_EQ(late.master->fault().code, sdo::abort_code::timeout);
  EXPECT_EQ(late.master->fault().index, 0x1000);  // the first step: the device type
}

TEST(Cia402Master, MissedSyncsShowAsStaleFeedbackNotAFault) {
  SimDriveParams p = drive(6);
  p.miss_every_nth_sync = 4;
  Rig r({p});
  ASSERT_GE(r.run_until([&] { return operational(r); }, 500), 0);
  int stale = 0;
  for (int n = 0; n < 40; ++n) {
    r.cycle();
    stale += !r.master->feedback(0).fresh;
  }
  EXPECT_EQ(stale, 10);
  EXPECT_EQ(r.master->fault().fault, MasterFault::none);
}

TEST(Cia402Master, HeartbeatLossAndEmergencyAreFaults) {
  Rig r({drive(1), drive(2)});
  ASSERT_GE(r.run_until([&] { return operational(r); }, 500), 0);
  for (int i = 0; i < 2; ++i) r.commands[i] = {true, false, {}};
  ASSERT_GE(r.run_until([&] { return r.master->feedback(1).status == DriveStatus::enabled; }, 20), 0);
  r.nodes[1]->stop_heartbeat();
  const int lost = r.run_until([&] { return r.master->fault().fault != MasterFault::none; }, 1000);
  ASSERT_GE(lost, 0);
  EXPECT_EQ(r.master->fault().fault, MasterFault::heartbeat_lost);
  EXPECT_EQ(r.master->fault().node, 2);
  EXPECT_LE(lost, 500 + 26);  // the timeout plus at most one heartbeat period (50 ms)
  EXPECT_EQ(r.master->feedback(1).status, DriveStatus::fault);
  r.cycle();
  EXPECT_EQ(r.nodes[1]->power_state(), PowerState::quick_stop_active);  // the lost drive is stopped

  Rig e({drive(7)});
  ASSERT_GE(e.run_until([&] { return operational(e); }, 500), 0);
  e.nodes[0]->inject_fault(0x2310);
  ASSERT_GE(e.run_until([&] { return e.master->fault().fault != MasterFault::none; }, 5), 0);
  EXPECT_EQ(e.master->fault().fault, MasterFault::emergency);
  EXPECT_EQ(e.master->fault().code, 0x2310u);
  EXPECT_EQ(e.master->feedback(0).status, DriveStatus::fault);
}

TEST(Cia402Master, MalformedAndForeignFramesAreFaults) {
  auto with_frame = [](const Frame& f) {
    Rig r({drive(1)});
    EXPECT_GE(r.run_until([&] { return operational(r); }, 500), 0);
    r.node_ports[0]->send(f);
    r.cycle();
    return r.master->fault().fault;
  };
  Frame short_tpdo = tpdo1_frame(1, {});
  short_tpdo.length = 5;
  EXPECT_EQ(with_frame(short_tpdo), MasterFault::bad_frame);
  Frame error;
  error.error = true;
  EXPECT_EQ(with_frame(error), MasterFault::bus_error);
  Frame foreign;
  foreign.id = 0x321, foreign.length = 8;
  EXPECT_EQ(with_frame(foreign), MasterFault::unexpected_frame);
}

TEST(Cia402Master, ARebootAfterTheStartIsAFaultALateBootUpIsNot) {
  Rig r({drive(1)});
  ASSERT_GE(r.run_until([&] { return operational(r); }, 500), 0);
  r.node_ports[0]->send(heartbeat_frame(1, NmtState::boot_up));  // the echo of the reset, late
  r.cycle();
  EXPECT_EQ(r.master->fault().fault, MasterFault::none);
  for (int n = 0; n < 60; ++n) r.cycle();  // heartbeats in state operational: it was started
  EXPECT_EQ(r.nodes[0]->nmt_state(), NmtState::operational);
  r.node_ports[0]->send(heartbeat_frame(1, NmtState::boot_up));  // now it rebooted
  r.cycle();
  EXPECT_EQ(r.master->fault().fault, MasterFault::heartbeat_lost);
}

TEST(Cia402Master, AConfigurationTheBusCannotCarryIsRefused) {
  // Twelve drives on one classic 1 Mbit/s bus at 400 µs: 5 ms of traffic per cycle.
  MemoryBus bus;
  MemoryBus::Port& port = bus.attach();
  MemoryBus::Port& listener = bus.attach();
  const std::uint8_t ids[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  MasterConfig c;                   // 400 µs, classic
  Cia402Master m(port, c, ids, 8);  // the master holds at most eight: still far too many
  m.begin_cycle();
  m.end_cycle();
  EXPECT_EQ(m.state(), MasterState::failed);
  EXPECT_EQ(m.fault().fault, MasterFault::bus_budget_exceeded);
  EXPECT_GT(m.fault().code, 2000u);  // the bus time it would need, µs
  Frame f;
  EXPECT_FALSE(listener.receive(f));  // nothing was sent: not even the NMT reset
  for (int i = 0; i < 8; ++i) EXPECT_NE(m.feedback(i).status, DriveStatus::enabled);
  // One drive per CAN FD bus at 1/5 Mbit/s fits the 400 µs cycle (233 µs).
  c.fd = true;
  Rig r({drive(1)}, c);
  EXPECT_GE(r.run_until([&] { return operational(r); }, 1000), 0);
}

TEST(Cia402Master, AMissingDriveIsABootTimeout) {
  MasterConfig c = test_config();
  c.boot_timeout_cycles = 50;
  Rig r({drive(1)}, c);
  r.ids.push_back(9);  // a second drive the bus does not have
  r.master = std::make_unique<Cia402Master>(*r.master_port, r.cfg, r.ids.data(), 2);
  r.run_until([&] { return r.master->state() == MasterState::failed; }, 200);
  EXPECT_EQ(r.master->fault().fault, MasterFault::boot_timeout);
  EXPECT_EQ(r.master->fault().node, 9);
}

}  // namespace
}  // namespace cograsp::hal::can
