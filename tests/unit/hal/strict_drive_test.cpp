// The simulated drive is as strict as a conformant CiA 301 / 402 device: every rule it keeps is
// broken once here and answered with its abort code (by name), and kept once and accepted; the
// configuration sequence the master used before it followed CiA 301 fails against it; the PDOs go
// as their transmission types say.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hal/can/cia402_master.hpp"
#include "hal/can/memory_bus.hpp"
#include "hal/can/sdo_abort.hpp"
#include "hal/can/sim_drive_node.hpp"

namespace cograsp::hal::can {
namespace {

namespace ac = sdo::abort_code;

// An SDO client and a strict drive (node 2) on an in-memory bus.
struct Bench {
  Bench()
      : drive([] {
          SimDriveParams p;
          p.node = 2;
          return p;
        }()) {
    client_port = &bus.attach(), drive_port = &bus.attach();
    drive.step(*drive_port, 1e-3);  // boot-up
    Frame f;
    while (client_port->receive(f)) {
    }
  }
  // One transfer to its end: 0, or the abort code.
  std::uint32_t transfer(bool write, std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::size_t size) {
    Frame out;
    std::uint8_t bytes[4];
    for (int k = 0; k < 4; ++k) bytes[k] = static_cast<std::uint8_t>(value >> (8 * k));
    const bool started = write ? client.start_download(2, index, sub, bytes, size, 50, out)
                               : client.start_upload(2, index, sub, 50, out);
    if (!started) return ac::general;
    client_port->send(out);
    for (int n = 0; n < 50 && client.status() == sdo::Status::busy; ++n) {
      drive.step(*drive_port, 1e-3);
      Frame in, next;
      bool send = false;
      while (client_port->receive(in))
        if (client.on_frame(in, next, send) && send) client_port->send(next);
      client.tick();
    }
    return client.status() == sdo::Status::done ? 0 : client.abort_code();
  }
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::size_t size) {
    return transfer(true, index, sub, value, size);
  }
  std::uint32_t read(std::uint16_t index, std::uint8_t sub) { return transfer(false, index, sub, 0, 0); }
  std::uint32_t read_value() const {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < client.size() && k < 4; ++k) v |= std::uint32_t{client.data()[k]} << (8 * k);
    return v;
  }
  MemoryBus bus;
  MemoryBus::Port *client_port, *drive_port;
  SimDriveNode drive;
  sdo::Client client;
};

struct Rule {
  const char* what;
  std::uint16_t index;
  std::uint8_t sub;
  std::uint32_t value;
  std::size_t size;
  std::uint32_t abort;
  const char* name;
};

TEST(StrictDrive, EveryRuleBrokenOnceIsRefusedWithItsAbortCode) {
  const Rule broken[] = {
      {"an object it has not", 0x2000, 0, 1, 1, 0x06020000, "object does not exist in the object dictionary"},
      {"a sub-index it has not", 0x1018, 9, 1, 4, 0x06090011, "sub-index does not exist"},
      {"a read-only object", 0x6041, 0, 1, 2, 0x06010002, "attempt to write a read only object"},
      {"a constant", 0x1018, 0, 4, 1, 0x06010002, "attempt to write a read only object"},
      {"too many bytes", 0x6060, 0, 10, 2, 0x06070012,
       "data type does not match, length of service parameter too high"},
      {"too few bytes", 0x1006, 0, 400, 2, 0x06070013, "data type does not match, length of service parameter too low"},
      {"a mode it has not", 0x6060, 0, 7, 1, 0x06090030, "invalid value for parameter (download only)"},
      {"a mapping of a valid PDO", 0x1600, 0, 0, 1, 0x06010000, "unsupported access to an object"},
      {"a transmission type the standard has not", 0x1800, 2, 250, 1, 0x06090030,
       "invalid value for parameter (download only)"},
      {"another COB-ID while valid", 0x1800, 1, 0x190, 4, 0x06090030, "invalid value for parameter (download only)"},
      {"a 29-bit COB-ID", 0x1800, 1, 0xA0000182, 4, 0x06090030, "invalid value for parameter (download only)"},
  };
  for (const Rule& r : broken) {
    Bench b;
    SCOPED_TRACE(r.what);
    const std::uint32_t got = b.write(r.index, r.sub, r.value, r.size);
    EXPECT_EQ(got, r.abort);
    EXPECT_STREQ(sdo::abort_name(got), r.name);
  }
  // The same objects written as the standard wants them.
  Bench ok;
  EXPECT_EQ(ok.write(0x6060, 0, 10, 1), 0u);
  EXPECT_EQ(ok.write(0x1006, 0, 400, 4), 0u);
  EXPECT_EQ(ok.write(0x1800, 2, 1, 1), 0u);
  EXPECT_EQ(ok.write(0x1800, 1, 0x182, 4), 0u);  // the same COB-ID while valid
  EXPECT_EQ(ok.read(0x1018, 1), 0u);
  EXPECT_EQ(ok.read(0x2000, 0), 0x06020000u);
}

TEST(StrictDrive, AMappingIsWrittenOnlyInvalidCountZeroAndWithinTheFrame) {
  Bench b;
  ASSERT_EQ(b.write(0x1A00, 1, 0x60640020, 4), ac::unsupported_access);  // still valid
  ASSERT_EQ(b.write(0x1800, 1, 0x80000182, 4), 0u);                      // invalid now
  EXPECT_EQ(b.write(0x1A00, 1, 0x60640020, 4), ac::unsupported_access);  // the count is 1, not 0
  ASSERT_EQ(b.write(0x1A00, 0, 0, 1), 0u);
  EXPECT_EQ(b.write(0x1A00, 1, 0x60720010, 4), ac::not_mappable);        // max torque: not mappable
  EXPECT_EQ(b.write(0x1A00, 1, 0x20000010, 4), ac::not_mappable);        // no such object
  EXPECT_EQ(b.write(0x1A00, 1, 0x60410020, 4), 0x06040043u);             // 32 bits of a 16-bit object
  EXPECT_EQ(b.write(0x1600, 1, 0x60400010, 4), ac::unsupported_access);  // RPDO1 still valid
  ASSERT_EQ(b.write(0x1A00, 1, 0x60410010, 4), 0u);
  ASSERT_EQ(b.write(0x1A00, 2, 0x60640020, 4), 0u);
  ASSERT_EQ(b.write(0x1A00, 3, 0x606C0020, 4), 0u);
  EXPECT_EQ(b.write(0x1A00, 0, 3, 1), ac::pdo_too_long);  // 80 bits on classic CAN
  EXPECT_EQ(b.write(0x1A00, 0, 9, 1), ac::value_too_high);
  EXPECT_EQ(b.write(0x1A00, 0, 2, 1), 0u);
  EXPECT_EQ(b.write(0x1800, 1, 0x182, 4), 0u);
  EXPECT_EQ(b.write(0x1A00, 0, 0, 1), ac::unsupported_access);  // valid again
  // An RPDO maps what can be written, not what can only be read.
  ASSERT_EQ(b.write(0x1400, 1, 0x80000202, 4), 0u);
  ASSERT_EQ(b.write(0x1600, 0, 0, 1), 0u);
  EXPECT_EQ(b.write(0x1600, 1, 0x60410010, 4), ac::not_mappable);
  EXPECT_EQ(b.write(0x1600, 1, 0x60710010, 4), 0u);
}

TEST(StrictDrive, TheMastersOldConfigurationSequenceFails) {
  // The steps the master sent before it followed CiA 301: mappings rewritten while their PDOs were
  // valid, no transmission types.
  struct Step {
    std::uint16_t index;
    std::uint8_t sub, size;
    std::uint32_t value;
  };
  const Step old[] = {{0x6060, 0, 1, 10},         {0x1006, 0, 4, 2000}, {0x1017, 0, 2, 50},
                      {0x1016, 1, 4, 0x7F0096},   {0x1600, 0, 1, 0},    {0x1600, 1, 4, 0x60400010},
                      {0x1600, 2, 4, 0x60710010}, {0x1600, 0, 1, 2},    {0x1A00, 0, 1, 0}};
  Bench b;
  std::size_t failed_at = 0;
  std::uint32_t abort = 0;
  for (const Step& s : old) {
    abort = b.write(s.index, s.sub, s.value, s.size);
    if (abort) break;
    ++failed_at;
  }
  EXPECT_EQ(failed_at, 4u);  // 0x1600:00 on the valid RPDO1
  EXPECT_STREQ(sdo::abort_name(abort), "unsupported access to an object");
}

TEST(StrictDrive, AsShippedItsTpdosAreEventDrivenConfiguredTheyFollowTheSync) {
  Bench b;
  b.client_port->send(nmt_frame(NmtCommand::start, 0));
  std::vector<Frame> seen;
  for (int n = 0; n < 5; ++n) {
    b.drive.step(*b.drive_port, 1e-3);
    Frame f;
    while (b.client_port->receive(f)) seen.push_back(f);
  }
  int tpdo1 = 0;
  for (const Frame& f : seen) tpdo1 += f.id == 0x182;
  EXPECT_EQ(tpdo1, 1);  // once, when its statusword first showed: no SYNC was sent
  EXPECT_EQ(b.drive.objects().tpdo(0).transmission, 255);
  // Synchronous (type 1): one per SYNC, none without.
  ASSERT_EQ(b.write(0x1800, 2, 1, 1), 0u);
  ASSERT_EQ(b.write(0x1801, 2, 2, 1), 0u);  // every second SYNC
  seen.clear();
  for (int n = 0; n < 6; ++n) {
    b.client_port->send(sync_frame());
    b.drive.step(*b.drive_port, 1e-3);
    b.drive.step(*b.drive_port, 1e-3);  // a step without a SYNC sends nothing
    Frame f;
    while (b.client_port->receive(f)) seen.push_back(f);
  }
  int t1 = 0, t2 = 0;
  for (const Frame& f : seen) t1 += f.id == 0x182, t2 += f.id == 0x282;
  EXPECT_EQ(t1, 6);
  EXPECT_EQ(t2, 3);
}

TEST(StrictDrive, AnRpdoOfTheWrongLengthIsAnEmergencyNotAValue) {
  Bench b;
  b.client_port->send(nmt_frame(NmtCommand::start, 0));
  b.drive.step(*b.drive_port, 1e-3);
  Frame f;
  while (b.client_port->receive(f)) {
  }
  b.client_port->send(rpdo_frame(2, {0x0006, 100}));  // 4 bytes against a shipped mapping of 2
  b.drive.step(*b.drive_port, 1e-3);
  std::vector<Frame> emcy;
  while (b.client_port->receive(f))
    if (f.id == 0x082) emcy.push_back(f);
  ASSERT_EQ(emcy.size(), 1u);
  EXPECT_EQ(emcy[0].data[0] | emcy[0].data[1] << 8, 0x8220);  // PDO length exceeded
  EXPECT_EQ(b.drive.objects().value(0x6040, 0), 0u);
  Frame shorter;
  shorter.id = 0x202, shorter.length = 1;
  b.client_port->send(shorter);
  b.drive.step(*b.drive_port, 1e-3);
  emcy.clear();
  while (b.client_port->receive(f))
    if (f.id == 0x082) emcy.push_back(f);
  ASSERT_EQ(emcy.size(), 1u);
  EXPECT_EQ(emcy[0].data[0] | emcy[0].data[1] << 8, 0x8210);  // not processed: length error
  Frame right;
  right.id = 0x202, right.length = 2, right.data[0] = 0x06;
  b.client_port->send(right);
  b.drive.step(*b.drive_port, 1e-3);
  EXPECT_EQ(b.drive.objects().value(0x6040, 0), 6u);
  EXPECT_EQ(b.drive.power_state(), cia402::PowerState::ready_to_switch_on);
}

TEST(StrictDrive, ResetCommunicationRestoresTheShippedParameters) {
  Bench b;
  ASSERT_EQ(b.write(0x1800, 1, 0x80000182, 4), 0u);
  ASSERT_EQ(b.write(0x1017, 0, 50, 2), 0u);
  ASSERT_EQ(b.write(0x6060, 0, 10, 1), 0u);
  b.client_port->send(nmt_frame(NmtCommand::reset_communication, 2));
  b.drive.step(*b.drive_port, 1e-3);
  EXPECT_EQ(b.drive.objects().value(0x1800, 1), 0x182u);
  EXPECT_EQ(b.drive.objects().value(0x1017, 0), 0u);
  EXPECT_EQ(b.drive.objects().value(0x6060, 0), 10u);  // not a communication object: kept
}

TEST(StrictDrive, AbortNamesAndInterpolationPeriods) {
  EXPECT_STREQ(sdo::abort_name(0x05040000), "SDO protocol timed out");
  EXPECT_STREQ(sdo::abort_name(0x12345678), "not a CiA 301 abort code");
  for (std::uint32_t us : {100u, 250u, 400u, 1000u, 2000u, 4000u, 10000u}) {
    const InterpolationPeriod p = interpolation_period(us);
    ASSERT_TRUE(p.exact) << us;
    double t = p.value;
    for (int k = 0; k < -p.index; ++k) t /= 10;
    EXPECT_NEAR(t, us * 1e-6, 1e-15) << us;
  }
  EXPECT_FALSE(interpolation_period(333).exact);  // 333 µs has no value <= 255 times a power of ten
  EXPECT_FALSE(interpolation_period(2555).exact);
  // The master refuses such a cycle before it sends anything.
  MemoryBus bus;
  MemoryBus::Port& port = bus.attach();
  MasterConfig c;
  c.cycle_us = 3330;
  const std::uint8_t node = 1;
  Cia402Master m(port, c, &node, 1);
  m.begin_cycle();
  EXPECT_EQ(m.fault().fault, MasterFault::bad_configuration);
  EXPECT_EQ(bus.frames(), 0u);
}

}  // namespace
}  // namespace cograsp::hal::can
