// The F/T sensor over CAN: a simulated sensor node and the HAL's sensor behind the master on an
// in-memory bus, classic and FD: calibrated, bias-free wrenches, saturation and fault bits, whole
// samples only, malformed frames as faults.
#include <gtest/gtest.h>

#include <memory>

#include "firmware/num/fixed_host.hpp"
#include "hal/can/cia402_master.hpp"
#include "hal/can/memory_bus.hpp"
#include "hal/can/sim_drive_node.hpp"
#include "hal/can/sim_ft_node.hpp"

namespace cograsp::hal::can {
namespace {

FtCalibration diagonal(double n_per_count, double nm_per_count) {
  FtCalibration c{};
  for (int i = 0; i < 6; ++i)
    c.matrix[i][i] = num::to_fixed_as<FtCalibration::Gain>(i < 3 ? n_per_count : nm_per_count);
  c.force_bias = {num::to_fixed_as<FixedFormats::Force>(1.5), {}, {}};
  return c;
}

struct FtRig {
  explicit FtRig(bool fd) : sensor(20, fd, diagonal(1.0 / 32, 1.0 / 1000)) {
    SimDriveParams d;
    d.node = 1, d.fd = fd;
    drive = std::make_unique<SimDriveNode>(d);
    SimFtParams f;
    f.node = 20, f.fd = fd;
    ft = std::make_unique<SimFtNode>(f);
    MasterConfig c;
    c.cycle_us = 2000;  // one drive and the sensor on one bus: 2 ms for classic CAN
    c.fd = fd;
    const std::uint8_t ids[] = {1};
    master = std::make_unique<Cia402Master>(*master_port, c, ids, 1);
    master->attach_sensor(sensor);
  }
  void cycle() {
    master->begin_cycle();
    master->end_cycle();
    drive->step(*drive_port, 2e-3);
    ft->step(*ft_port, 2e-3);
  }
  MemoryBus bus;
  MemoryBus::Port* master_port = &bus.attach();
  MemoryBus::Port* drive_port = &bus.attach();
  MemoryBus::Port* ft_port = &bus.attach();
  CanFtSensor sensor;
  std::unique_ptr<SimDriveNode> drive;
  std::unique_ptr<SimFtNode> ft;
  std::unique_ptr<Cia402Master> master;
};

TEST(CanFtSensor, CalibratedWrenchesEverySyncClassicAndFd) {
  for (bool fd : {false, true}) {
    FtRig r(fd);
    for (int n = 0; n < 500 && r.master->state() != MasterState::operational; ++n) r.cycle();
    ASSERT_EQ(r.master->state(), MasterState::operational) << describe(r.master->fault().fault);
    const double w[6] = {95.0, -3.25, 12.0, 0.5, -0.125, 1.75};
    for (int i = 0; i < 6; ++i) r.ft->wrench[i] = w[i];
    r.cycle();
    r.cycle();
    const std::uint32_t c0 = r.sensor.sample().counter;
    r.cycle();
    const FtSample<FixedFormats> s = r.sensor.sample();
    EXPECT_EQ(s.counter, c0 + 1);                                  // one whole sample per cycle
    EXPECT_NEAR(num::to_double(s.force.x), 95.0 - 1.5, 1.0 / 64);  // bias removed, to the resolution
    EXPECT_NEAR(num::to_double(s.force.y), -3.25, 1.0 / 64);
    EXPECT_NEAR(num::to_double(s.force.z), 12.0, 1.0 / 64);
    EXPECT_NEAR(num::to_double(s.moment.x), 0.5, 1e-3);  // moments: a count is 1e-3 N m
    EXPECT_NEAR(num::to_double(s.moment.y), -0.125, 1e-3);
    EXPECT_NEAR(num::to_double(s.moment.z), 1.75, 1e-3);
    EXPECT_EQ(s.saturated, 0);
    EXPECT_FALSE(s.error);
    r.ft->wrench[2] = 5000;  // beyond 32767 counts of 1/32 N
    r.ft->fault = true;
    r.cycle();
    r.cycle();
    EXPECT_EQ(r.sensor.sample().saturated, 1 << 2);
    EXPECT_TRUE(r.sensor.sample().error);
    EXPECT_EQ(r.master->fault().fault, MasterFault::none);
  }
}

TEST(CanFtSensor, ATornSampleIsNotTakenAndABadFrameIsAFault) {
  CanFtSensor s(20, false, diagonal(1.0 / 32, 1.0 / 1000));
  FtCounts c{};
  c.counts[0] = 320, c.counter = 7;
  ASSERT_TRUE(s.on_frame(ft_force_frame(20, c)));
  s.begin_cycle();  // the moment frame is missing: no sample
  EXPECT_EQ(s.sample().counter, 0u);
  c.counter = 8;
  ASSERT_TRUE(s.on_frame(ft_force_frame(20, c)));
  c.counter = 9;  // from another measurement
  ASSERT_TRUE(s.on_frame(ft_moment_frame(20, c)));
  s.begin_cycle();
  EXPECT_EQ(s.sample().counter, 0u);
  c.counter = 10;
  ASSERT_TRUE(s.on_frame(ft_force_frame(20, c)));
  ASSERT_TRUE(s.on_frame(ft_moment_frame(20, c)));
  s.begin_cycle();
  EXPECT_EQ(s.sample().counter, 1u);
  EXPECT_NEAR(num::to_double(s.sample().force.x), 10.0 - 1.5, 1e-6);

  FtRig r(false);
  for (int n = 0; n < 500 && r.master->state() != MasterState::operational; ++n) r.cycle();
  Frame bad = ft_force_frame(20, {});
  bad.length = 6;
  r.ft_port->send(bad);
  r.cycle();
  EXPECT_EQ(r.master->fault().fault, MasterFault::bad_frame);
  EXPECT_EQ(r.master->fault().node, 20);
}

}  // namespace
}  // namespace cograsp::hal::can
