// The master's frames against CiA 301 and CiA 402 byte for byte, written here from the standards,
// not from our codecs: SDO command specifiers and byte order, mapping words, the order in which a
// PDO is configured, NMT, SYNC, heartbeat, EMCY, the PDOs and the power state machine's words.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "hal/can/cia402_master.hpp"
#include "hal/can/memory_bus.hpp"
#include "hal/can/sim_drive_node.hpp"

namespace cograsp::hal::can {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes payload(const Frame& f) {
  return Bytes(f.data, f.data + f.length);
}

// One master and one strict drive on an in-memory bus, every frame recorded in order.
struct Wire {
  explicit Wire(std::uint8_t node, bool fd = false)
      : drive([&] {
          SimDriveParams p;
          p.node = node, p.fd = fd;
          return p;
        }()) {
    cfg.cycle_us = 2000, cfg.fd = fd;
    master_port = &bus.attach(), drive_port = &bus.attach(), tap = &bus.attach();
    ids[0] = node;
    master = std::make_unique<Cia402Master>(*master_port, cfg, ids, 1);
  }
  void cycle(bool enable = false) {
    master->begin_cycle();
    master->command(0, {enable, false, {}});
    master->end_cycle();
    drive.step(*drive_port, cfg.cycle_us * 1e-6);
    Frame f;
    while (tap->receive(f)) frames.push_back(f);
  }
  std::vector<Frame> with_id(std::uint32_t id) const {
    std::vector<Frame> out;
    for (const Frame& f : frames)
      if (f.id == id) out.push_back(f);
    return out;
  }
  MasterConfig cfg;
  MemoryBus bus;
  MemoryBus::Port *master_port, *drive_port, *tap;
  SimDriveNode drive;
  std::uint8_t ids[1];
  std::unique_ptr<Cia402Master> master;
  std::vector<Frame> frames;
};

struct Write {
  std::uint16_t index;
  std::uint8_t sub;
  std::uint32_t value;
  int size;  // 0: an upload (read)
};

// CiA 301 7.2.4.3: an SDO request's command byte and its object, little-endian.
Write decode_request(const Frame& f) {
  const std::uint8_t cs = f.data[0];
  const std::uint16_t index = static_cast<std::uint16_t>(f.data[1] | f.data[2] << 8);
  if (cs == 0x40) return {index, f.data[3], 0, 0};
  const int size = 4 - ((cs >> 2) & 3);  // expedited (e = s = 1): n unused bytes in bits 2-3
  std::uint32_t v = 0;
  for (int k = 0; k < size; ++k) v |= std::uint32_t{f.data[4 + k]} << (8 * k);
  return {index, f.data[3], v, size};
}

TEST(Cia301Wire, TheConfigurationOfADriveIsTheStandardsSequence) {
  Wire w(3);
  for (int n = 0; n < 400 && w.master->state() != MasterState::operational; ++n) w.cycle();
  ASSERT_EQ(w.master->state(), MasterState::operational) << describe(w.master->fault().fault);
  std::vector<Write> got;
  for (const Frame& f : w.with_id(0x603)) {
    ASSERT_EQ(f.length, 8);
    ASSERT_TRUE(f.data[0] == 0x40 || f.data[0] == 0x2F || f.data[0] == 0x2B || f.data[0] == 0x23)
        << "command specifier " << int{f.data[0]};
    got.push_back(decode_request(f));
  }
  // Written from CiA 301 (PDO configuration: invalidate, transmission type, count 0, entries, count,
  // validate) and CiA 402 (objects and their sizes), for node 3 at a 2 ms cycle.
  const std::vector<Write> expected = {
      {0x1000, 0, 0, 0},          {0x1018, 1, 0, 0},          {0x1018, 2, 0, 0},          {0x1018, 3, 0, 0},
      {0x1018, 4, 0, 0},          {0x6060, 0, 10, 1},         {0x1005, 0, 0x80, 4},       {0x1006, 0, 2000, 4},
      {0x60C2, 1, 200, 1},        {0x60C2, 2, 0xFB, 1},       {0x1017, 0, 50, 2},         {0x1016, 1, 0x007F0096, 4},
      {0x6072, 0, 1000, 2},       {0x605A, 0, 2, 2},          {0x1400, 1, 0x80000203, 4}, {0x1400, 2, 1, 1},
      {0x1600, 0, 0, 1},          {0x1600, 1, 0x60400010, 4}, {0x1600, 2, 0x60710010, 4}, {0x1600, 0, 2, 1},
      {0x1400, 1, 0x00000203, 4}, {0x1800, 1, 0x80000183, 4}, {0x1800, 2, 1, 1},          {0x1A00, 0, 0, 1},
      {0x1A00, 1, 0x60410010, 4}, {0x1A00, 2, 0x60640020, 4}, {0x1A00, 0, 2, 1},          {0x1800, 1, 0x00000183, 4},
      {0x1801, 1, 0x80000283, 4}, {0x1801, 2, 1, 1},          {0x1A01, 0, 0, 1},          {0x1A01, 1, 0x606C0020, 4},
      {0x1A01, 0, 1, 1},          {0x1801, 1, 0x00000283, 4}, {0x6076, 0, 0, 0},          {0x608F, 1, 0, 0},
      {0x603F, 0, 0, 0},          {0x6061, 0, 0, 0},
  };
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k));
    EXPECT_EQ(got[k].index, expected[k].index);
    EXPECT_EQ(got[k].sub, expected[k].sub);
    EXPECT_EQ(got[k].value, expected[k].value);
    EXPECT_EQ(got[k].size, expected[k].size);
  }
  // 0x60C2 is value x 10^index s: 2000 µs = 200 x 10^-5 s (index -5 = 0xFB).
  const InterpolationPeriod ip = interpolation_period(2000);
  EXPECT_TRUE(ip.exact);
  EXPECT_NEAR(ip.value * std::pow(10.0, ip.index), 2000e-6, 1e-18);
}

TEST(Cia301Wire, SdoFramesHaveTheStandardsCommandBytesAndByteOrder) {
  Wire w(3);
  for (int n = 0; n < 400 && w.master->state() != MasterState::operational; ++n) w.cycle();
  const std::vector<Frame> requests = w.with_id(0x603), responses = w.with_id(0x583);
  ASSERT_EQ(requests.size(), responses.size());
  // Upload of 0x1000:00: ccs 2 (0x40); the answer expedited, 4 bytes (0x43), profile 402 = 0x0192.
  EXPECT_EQ(payload(requests[0]), (Bytes{0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0}));
  EXPECT_EQ(payload(responses[0]), (Bytes{0x43, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00}));
  // Download of 0x6060:00 = 10, one byte: 0x2F; the server's confirmation scs 3 (0x60).
  EXPECT_EQ(payload(requests[5]), (Bytes{0x2F, 0x60, 0x60, 0x00, 0x0A, 0, 0, 0}));
  EXPECT_EQ(payload(responses[5]), (Bytes{0x60, 0x60, 0x60, 0x00, 0, 0, 0, 0}));
  // Two bytes (0x2B): heartbeat 50 ms; four bytes (0x23): a mapping word, little-endian.
  EXPECT_EQ(payload(requests[10]), (Bytes{0x2B, 0x17, 0x10, 0x00, 0x32, 0x00, 0, 0}));
  EXPECT_EQ(payload(requests[17]), (Bytes{0x23, 0x00, 0x16, 0x01, 0x10, 0x00, 0x40, 0x60}));
}

TEST(Cia301Wire, NmtSyncHeartbeatPdosAndThePowerStateMachine) {
  Wire w(3);
  for (int n = 0; n < 400 && w.master->state() != MasterState::operational; ++n) w.cycle();
  w.cycle(false);
  for (int n = 0; n < 40; ++n) w.cycle(true);  // 80 ms: a heartbeat (50 ms) since the start
  const std::vector<Frame> nmt = w.with_id(0x000);
  ASSERT_GE(nmt.size(), 2u);
  EXPECT_EQ(payload(nmt[0]), (Bytes{0x82, 0x00}));  // reset communication, all nodes
  EXPECT_EQ(payload(nmt[1]), (Bytes{0x01, 0x00}));  // start remote node, all nodes
  EXPECT_EQ(w.with_id(0x703).front().length, 1);
  EXPECT_EQ(w.with_id(0x703).front().data[0], 0x00);  // boot-up
  EXPECT_EQ(w.with_id(0x703).back().data[0], 0x05);   // operational
  const std::vector<Frame> sync = w.with_id(0x080);
  ASSERT_FALSE(sync.empty());
  for (const Frame& f : sync) EXPECT_EQ(f.length, 0);
  // RPDO1 0x203: controlword, target torque; the controlwords disable voltage 0x00 (not yet asked
  // to enable), shutdown 0x06, switch on 0x07, enable operation 0x0F; TPDO1 0x183: statusword then position; statusword
  // switch on disabled 0x0240 (bit 6), ready to switch on 0x0221, switched on 0x0233, operation enabled 0x0237.
  std::vector<std::uint16_t> controlwords, statuswords;
  for (const Frame& f : w.with_id(0x203)) {
    ASSERT_EQ(f.length, 4);
    const std::uint16_t cw = static_cast<std::uint16_t>(f.data[0] | f.data[1] << 8);
    if (controlwords.empty() || controlwords.back() != cw) controlwords.push_back(cw);
  }
  for (const Frame& f : w.with_id(0x183)) {
    ASSERT_EQ(f.length, 6);
    const std::uint16_t sw = static_cast<std::uint16_t>(f.data[0] | f.data[1] << 8);
    if (statuswords.empty() || statuswords.back() != sw) statuswords.push_back(sw);
  }
  EXPECT_EQ(controlwords, (std::vector<std::uint16_t>{0x0000, 0x0006, 0x0007, 0x000F}));
  EXPECT_EQ(statuswords, (std::vector<std::uint16_t>{0x0240, 0x0221, 0x0233, 0x0237}));
  for (const Frame& f : w.with_id(0x283)) EXPECT_EQ(f.length, 4);  // TPDO2: velocity
  // One TPDO1 per SYNC once configured synchronous (type 1), none between them.
  std::size_t tpdos = 0, syncs = 0;
  bool operational = false;
  for (const Frame& f : w.frames) {
    if (f.id == 0x000 && f.data[0] == 0x01) operational = true;
    if (!operational) continue;
    syncs += f.id == 0x080;
    tpdos += f.id == 0x183;
  }
  EXPECT_EQ(tpdos, syncs);
}

TEST(Cia301Wire, AnEmergencyIsEightBytesErrorCodeFirst) {
  Wire w(3);
  for (int n = 0; n < 400 && w.master->state() != MasterState::operational; ++n) w.cycle();
  w.drive.inject_fault(0x2310);  // CiA 402: continuous over-current
  for (int n = 0; n < 3; ++n) w.cycle();
  const std::vector<Frame> emcy = w.with_id(0x083);
  ASSERT_EQ(emcy.size(), 1u);
  EXPECT_EQ(payload(emcy[0]), (Bytes{0x10, 0x23, 0x01, 0, 0, 0, 0, 0}));  // code, error register, 5 bytes
  EXPECT_EQ(w.master->fault().fault, MasterFault::emergency);
  EXPECT_EQ(w.master->fault().code, 0x2310u);
}

TEST(Cia301Wire, OnCanFdAllFeedbackIsOneTpdoAndTpdo2StaysInvalid) {
  Wire w(4, true);
  for (int n = 0; n < 400 && w.master->state() != MasterState::operational; ++n) w.cycle();
  ASSERT_EQ(w.master->state(), MasterState::operational) << describe(w.master->fault().fault);
  for (int n = 0; n < 5; ++n) w.cycle(true);
  for (const Frame& f : w.with_id(0x184)) EXPECT_TRUE(f.fd && f.length == 12);  // 10 bytes, sent as 12
  EXPECT_TRUE(w.with_id(0x284).empty());
  EXPECT_FALSE(w.drive.objects().tpdo(1).valid);
}

}  // namespace
}  // namespace cograsp::hal::can
