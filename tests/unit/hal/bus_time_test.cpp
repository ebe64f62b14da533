// The bus-time arithmetic against closed forms and an independent count: the worst-case number of
// stuff bits, found by trying every bit string, and the published frame lengths.
// Tolerances: the times are whole bits at whole bit rates, exact but for the conversion to µs
// (1e-9 µs is rounding).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "hal/can/bus_budget.hpp"

namespace cograsp::hal::can {
namespace {

// Stuff bits CAN inserts into `bits`: after five equal bits in a row (stuff bits included) a bit of
// the other value.
int stuff_bits(const std::vector<int>& bits) {
  int inserted = 0, run = 0, last = -1;
  for (int b : bits) {
    run = b == last ? run + 1 : 1;
    last = b;
    if (run == 5) {
      ++inserted;
      last = 1 - b, run = 1;  // the stuff bit starts the next run
    }
  }
  return inserted;
}

TEST(BusTime, WorstCaseStuffingIsOneBitInFourAfterTheFirst) {
  // The formulas' stuffing term, floor((L - 1) / 4) for a span of L stuffed bits (a stuff bit after
  // the span's last bit included, as CAN inserts it), against every string of L bits.
  for (int L = 1; L <= 20; ++L) {
    int worst = 0;
    for (unsigned pattern = 0; pattern < (1u << L); ++pattern) {
      std::vector<int> bits(static_cast<std::size_t>(L));
      for (int i = 0; i < L; ++i) bits[static_cast<std::size_t>(i)] = static_cast<int>((pattern >> i) & 1u);
      worst = std::max(worst, stuff_bits(bits));
    }
    EXPECT_EQ(worst, (L - 1) / 4) << "L = " << L;
  }
}

TEST(BusTime, ClassicFramesHaveThePublishedWorstCaseLengths) {
  // 47 + 8n bits without stuffing plus floor((33 + 8n) / 4): 55 bits for no data, 135 for 8 bytes.
  EXPECT_EQ(classic_frame_bits(0).nominal, 55);
  EXPECT_EQ(classic_frame_bits(8).nominal, 135);
  for (int n = 0; n <= 8; ++n) {
    EXPECT_EQ(classic_frame_bits(n).nominal, 47 + 8 * n + (33 + 8 * n) / 4);
    EXPECT_EQ(classic_frame_bits(n).data, 0);
  }
}

TEST(BusTime, FdFramesPadTheirDataAndSwitchRates) {
  EXPECT_EQ(fd_padded_length(8), 8);
  EXPECT_EQ(fd_padded_length(9), 12);
  EXPECT_EQ(fd_padded_length(10), 12);
  EXPECT_EQ(fd_padded_length(17), 20);
  EXPECT_EQ(fd_padded_length(64), 64);
  EXPECT_EQ(fd_padded_length(65), -1);
  // The nominal-rate part does not depend on the data; the data part grows with the padded length,
  // by 8 bits per byte plus stuffing, and by 4 CRC bits and one fixed stuff bit above 16 bytes.
  for (int n = 0; n <= 64; ++n) EXPECT_EQ(fd_frame_bits(n).nominal, 34);
  EXPECT_EQ(fd_frame_bits(9).data, fd_frame_bits(12).data);
  EXPECT_EQ(fd_frame_bits(0).data, 1 + 4 + (22 - 1) / 4 - 4 + 4 + 17 + 6);
  EXPECT_EQ(fd_frame_bits(20).data - fd_frame_bits(16).data, 8 * 4 + ((22 + 160 - 1) / 4 - (22 + 128 - 1) / 4) + 4 + 1);
}

TEST(BusTime, BudgetAddsSyncDevicesAndHeartbeats) {
  const BusAssignment classic{"can0", {BusKind::classic, 1000000, 1000000, 2, 1}};
  const BusBudget b = bus_budget({classic}, 400e-6, 0.2);
  ASSERT_EQ(b.buses.size(), 1u);
  // SYNC 55; per drive RPDO 4 B (95), TPDO 6 B (115), TPDO 4 B (95); the sensor 2 x 8 B (135);
  // 3 heartbeats of 1 byte (65 each): bits at 1 Mbit/s are microseconds.
  const double expected_us = 55 + 2 * (95 + 115 + 95) + 2 * 135 + 3 * 65;
  EXPECT_NEAR(b.buses[0].time_s * 1e6, expected_us, 1e-9);
  EXPECT_EQ(b.buses[0].frames, 1 + 2 * 3 + 2 + 3);
  EXPECT_FALSE(b.fits);  // 1130 us
  EXPECT_NEAR(b.shortest_cycle_s * 1e6, expected_us / 0.8, 1e-9);
  // At the shortest cycle it fits; a hair below it does not.
  EXPECT_TRUE(bus_budget({classic}, b.shortest_cycle_s * (1 + 1e-12), 0.2).fits);
  EXPECT_FALSE(bus_budget({classic}, b.shortest_cycle_s * (1 - 1e-9), 0.2).fits);
}

TEST(BusTime, TwelveDrivesDoNotFitOneClassicBusAt400us) {
  const BusBudget one = bus_budget({{"can0", {BusKind::classic, 1000000, 1000000, 12, 2}}}, 400e-6, 0.0);
  EXPECT_FALSE(one.fits);
  EXPECT_GT(one.buses[0].time_s, 10 * 400e-6);  // not even close: 5.2 ms
}

}  // namespace
}  // namespace cograsp::hal::can
