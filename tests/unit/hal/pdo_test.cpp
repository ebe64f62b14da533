// The cyclic frames round-trip through their codecs, and a frame with the wrong identifier, length
// or kind is refused rather than misread.
#include <gtest/gtest.h>

#include "hal/can/pdo.hpp"

namespace cograsp::hal::can {
namespace {

TEST(Pdo, CyclicFramesRoundTrip) {
  const DriveCommandPdo cmd{0x000F, -732};
  DriveCommandPdo c{};
  ASSERT_TRUE(decode_rpdo(rpdo_frame(7, cmd), 7, c));
  EXPECT_EQ(c.controlword, cmd.controlword);
  EXPECT_EQ(c.target_torque_permille, cmd.target_torque_permille);

  const DriveFeedbackPdo fb{0x0237, -123456789, 987654};
  DriveFeedbackPdo f{};
  ASSERT_TRUE(decode_tpdo_fd(tpdo_fd_frame(7, fb), 7, f));
  EXPECT_EQ(f.statusword, fb.statusword);
  EXPECT_EQ(f.position, fb.position);
  EXPECT_EQ(f.velocity, fb.velocity);
  DriveFeedbackPdo g{};
  ASSERT_TRUE(decode_tpdo1(tpdo1_frame(7, fb), 7, g));
  ASSERT_TRUE(decode_tpdo2(tpdo2_frame(7, fb), 7, g));
  EXPECT_EQ(g.statusword, fb.statusword);
  EXPECT_EQ(g.position, fb.position);
  EXPECT_EQ(g.velocity, fb.velocity);

  Emergency e{};
  ASSERT_TRUE(decode_emcy(emcy_frame(7, {0x2310, 0x03}), 7, e));
  EXPECT_EQ(e.error_code, 0x2310);
  EXPECT_EQ(e.error_register, 0x03);
  NmtState s{};
  ASSERT_TRUE(decode_heartbeat(heartbeat_frame(7, NmtState::operational), 7, s));
  EXPECT_EQ(s, NmtState::operational);
}

TEST(Pdo, WrongIdentifierLengthOrKindIsRefused) {
  DriveCommandPdo c{};
  EXPECT_FALSE(decode_rpdo(rpdo_frame(7, {}), 8, c));  // another node's
  Frame f = rpdo_frame(7, {});
  f.length = 3;
  EXPECT_FALSE(decode_rpdo(f, 7, c));
  DriveFeedbackPdo fb{};
  Frame t = tpdo_fd_frame(7, {});
  t.fd = false;  // a classic frame where an FD one belongs
  EXPECT_FALSE(decode_tpdo_fd(t, 7, fb));
  t = tpdo1_frame(7, {});
  t.error = true;
  EXPECT_FALSE(decode_tpdo1(t, 7, fb));
  NmtState s{};
  Frame h = heartbeat_frame(7, NmtState::operational);
  h.data[0] = 0x33;  // no such NMT state
  EXPECT_FALSE(decode_heartbeat(h, 7, s));
  h.data[0] = 0x85;  // the toggle bit set: operational
  EXPECT_TRUE(decode_heartbeat(h, 7, s));
  Emergency e{};
  Frame m = emcy_frame(7, {});
  m.length = 7;
  EXPECT_FALSE(decode_emcy(m, 7, e));
}

}  // namespace
}  // namespace cograsp::hal::can
