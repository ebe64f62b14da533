// The fixed-point controller through app::run_cycle with its drives and F/T sensors on CAN: every
// drive and sensor a simulated CANopen node on a CAN FD bus of its own (the assignment that fits
// 400 µs, docs/can-bus.md), each bus with its CiA 402 master. The controller sees only the hal
// interfaces, exactly as in the SIL bench: it enables the drives, tares the sensors and starts
// pressing, and its torque commands arrive at the drives to the per mille.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <memory>
#include <vector>

#include "firmware/app/control_cycle.hpp"
#include "hal/can/can_drive.hpp"
#include "hal/can/memory_bus.hpp"
#include "hal/can/sim_drive_node.hpp"
#include "hal/can/sim_ft_node.hpp"
#include "hal/sim/sim_devices.hpp"
#include "tests/support/control_replay.hpp"

namespace cograsp::test {
namespace {

using namespace hal::can;

TEST(ControlCycleOverCan, EnablesTaresAndPressesThroughCiA402Masters) {
  const char* dir = std::getenv("COGRASP_PLAN_DIR");
  if (!dir) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const ControlReplay replay(dir);
  ASSERT_EQ(replay.table_status, tables::TableError::ok);
  control::FixedController controller(replay.fixed_config, *replay.interpolator);
  controller.boot(replay.table_status);

  MasterConfig mc;  // 400 µs, CAN FD 1/5 Mbit/s, a fifth of the cycle free
  mc.fd = true;
  constexpr std::uint32_t kRated_mNm = 20000;  // 20 N m rated: per mille steps of 20 mN m
  std::vector<std::unique_ptr<MemoryBus>> buses;
  std::vector<std::unique_ptr<SimDriveNode>> drive_nodes;
  std::vector<std::unique_ptr<SimFtNode>> ft_nodes;
  std::vector<MemoryBus::Port*> node_ports;
  std::vector<std::unique_ptr<Cia402Master>> masters;
  std::vector<std::unique_ptr<CanDrive>> drives;
  std::vector<std::unique_ptr<CanFtSensor>> sensors;
  tables::RobotReference start[2];
  replay.interpolator->at_with_joints(0, start);
  const std::uint8_t node_id[] = {1};
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      buses.push_back(std::make_unique<MemoryBus>());
      SimDriveParams p;
      p.node = 1, p.fd = true, p.rated_torque_mNm = kRated_mNm;
      p.rotor_inertia_kg_m2 = 1e4;  // a motor that hardly moves in the test's 0.1 s
      p.initial_angle_rad = num::to_double(start[r].q[j]) / replay.double_config.robots[r].inverse_gear[j];
      drive_nodes.push_back(std::make_unique<SimDriveNode>(p));
      MemoryBus::Port& master_port = buses.back()->attach();
      node_ports.push_back(&buses.back()->attach());
      masters.push_back(std::make_unique<Cia402Master>(master_port, mc, node_id, 1));
      drives.push_back(std::make_unique<CanDrive>(*masters.back(), 0));
    }
  FtCalibration cal{};
  for (int i = 0; i < 6; ++i) cal.matrix[i][i] = num::to_fixed_as<FtCalibration::Gain>(i < 3 ? 1.0 / 32 : 1e-3);
  for (int r = 0; r < 2; ++r) {
    buses.push_back(std::make_unique<MemoryBus>());
    SimFtParams p;
    p.node = 20, p.fd = true;
    ft_nodes.push_back(std::make_unique<SimFtNode>(p));
    MemoryBus::Port& master_port = buses.back()->attach();
    node_ports.push_back(&buses.back()->attach());
    sensors.push_back(std::make_unique<CanFtSensor>(20, true, cal));
    masters.push_back(std::make_unique<Cia402Master>(master_port, mc, node_id, 0));
    masters.back()->attach_sensor(*sensors.back());
  }

  hal::sim::SimClock clock;
  app::Hardware<control::FixedControl> hw{&clock, {}, {sensors[0].get(), sensors[1].get()}};
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) hw.drives[r][j] = drives[static_cast<std::size_t>(6 * r + j)].get();

  // The CAN side comes up first (reset, boot-up, SDO configuration, start), as a controller's
  // start-up does it; the control cycle starts on buses that deliver fresh feedback.
  auto bus_cycle = [&](const std::function<void()>& between) {
    for (auto& m : masters) m->begin_cycle();
    between();
    for (auto& m : masters) m->end_cycle();
    for (std::size_t k = 0; k < 12; ++k) drive_nodes[k]->step(*node_ports[k], 400e-6);
    for (std::size_t k = 0; k < 2; ++k) ft_nodes[k]->step(*node_ports[12 + k], 400e-6);
  };
  auto all_operational = [&] {
    bool all = true;
    for (auto& m : masters) all = all && m->state() == MasterState::operational;
    return all;
  };
  int startup = 0;
  for (; startup < 2000 && !all_operational(); ++startup) bus_cycle([] {});
  for (auto& m : masters)
    ASSERT_EQ(m->state(), MasterState::operational) << describe(m->fault().fault) << " node " << int(m->fault().node)
                                                    << " index " << m->fault().index << " code " << m->fault().code;
  bus_cycle([] {});  // one SYNC more: the first fresh feedback

  control::FixedCycleOutputs last{};
  double worst_torque_error = 0;
  int compared = 0;
  bool saw_tare = false;
  for (int n = 0; n < 3000 && controller.mode() != control::Mode::press; ++n) {
    bus_cycle([&] {
      // The drives apply what the previous cycle commanded: compare before the next command.
      for (int k = 0; k < 12 && controller.mode() == control::Mode::tare; ++k) {
        const double commanded = num::to_double(last.drives[k / 6][k % 6].torque);
        worst_torque_error = std::max(
            worst_torque_error, std::abs(drive_nodes[static_cast<std::size_t>(k)]->applied_torque_N_m() - commanded));
        ++compared;
      }
      saw_tare = saw_tare || controller.mode() == control::Mode::tare;
      app::run_cycle(hw, controller,
                     [&](const control::FixedCycleInputs&, const control::FixedCycleOutputs& out) { last = out; });
    });
    ASSERT_EQ(controller.fault().fault, control::Fault::none)
        << "cycle " << n << ": " << control::describe(controller.fault().fault) << ", robot "
        << int(controller.fault().robot) << " channel " << int(controller.fault().channel);
  }
  for (auto& m : masters)
    EXPECT_EQ(m->fault().fault, MasterFault::none)
        << describe(m->fault().fault) << " node " << int(m->fault().node) << " at cycle " << m->cycle();
  EXPECT_TRUE(saw_tare);
  EXPECT_EQ(controller.mode(), control::Mode::press);
  ASSERT_GT(compared, 0);
  EXPECT_LE(worst_torque_error, 0.5 * kRated_mNm * 1e-6 + 1e-9);  // half a per mille step
  std::printf(
      "controller over CAN: buses up after %d cycles, pressing after %u more; %d torque commands matched "
      "to %.4f N m\n",
      startup, controller.cycle(), compared, worst_torque_error);
}

}  // namespace
}  // namespace cograsp::test
