// The replay recording's format: what is written reads back, and every malformed recording is
// refused with its own reason instead of being misread.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "firmware/app/replay.hpp"

namespace cograsp::app {
namespace {

std::vector<std::uint8_t> recording(std::uint32_t cycles) {
  std::vector<std::uint8_t> bytes(replay_size(cycles), 0);
  write_replay_header(cycles, bytes.data());
  control::FixedControllerConfig config{};
  config.period_us = 400;
  config.model_hash = 0x0123456789abcdefull;
  std::memcpy(bytes.data() + replay_config_offset(), &config, sizeof(config));
  for (std::uint32_t n = 0; n < cycles; ++n) {
    control::FixedCycleInputs in{};
    in.timing.cycle = n;
    in.drives[1][5].position.raw = static_cast<std::int32_t>(1000 + n);
    std::memcpy(bytes.data() + replay_inputs_offset(n), &in, sizeof(in));
    control::FixedCycleOutputs out{};
    out.drives[0][2].torque.raw = -static_cast<std::int32_t>(n);
    out.drives[0][2].enable = n % 2 == 0;
    std::memcpy(bytes.data() + replay_outputs_offset(cycles, n), &out, sizeof(out));
  }
  return bytes;
}

TEST(Replay, ReadsBackWhatWasWritten) {
  const auto bytes = recording(5);
  ReplayView v;
  ASSERT_EQ(v.open(bytes.data(), bytes.size()), ReplayError::ok);
  EXPECT_EQ(v.cycles(), 5u);
  control::FixedControllerConfig config{};
  v.config(config);
  EXPECT_EQ(config.period_us, 400u);
  EXPECT_EQ(config.model_hash, 0x0123456789abcdefull);
  for (std::uint32_t n = 0; n < 5; ++n) {
    control::FixedCycleInputs in{};
    v.inputs(n, in);
    EXPECT_EQ(in.timing.cycle, n);
    EXPECT_EQ(in.drives[1][5].position.raw, static_cast<std::int32_t>(1000 + n));
    control::FixedCycleOutputs out{};
    v.outputs(n, out);
    EXPECT_EQ(out.drives[0][2].torque.raw, -static_cast<std::int32_t>(n));
    EXPECT_EQ(out.drives[0][2].enable, n % 2 == 0);
  }
}

TEST(Replay, RefusesMalformedRecordings) {
  const auto good = recording(3);
  ReplayView v;
  EXPECT_EQ(v.open(good.data(), kReplayHeaderSize - 1), ReplayError::too_short);
  auto bad = good;
  bad[0] ^= 1;
  EXPECT_EQ(v.open(bad.data(), bad.size()), ReplayError::bad_magic);
  bad = good, bad[4] = static_cast<std::uint8_t>(kReplayVersion + 1);
  EXPECT_EQ(v.open(bad.data(), bad.size()), ReplayError::bad_version);
  for (std::size_t field : {8u, 12u, 16u}) {  // each struct size
    bad = good, bad[field] += 4;
    EXPECT_EQ(v.open(bad.data(), bad.size()), ReplayError::layout_mismatch) << field;
  }
  bad = good, bad[20] = 4;  // one cycle more than stored
  EXPECT_EQ(v.open(bad.data(), bad.size()), ReplayError::bad_length);
  bad = good, bad[23] = 0xFF;  // a cycle count whose size would wrap in 32 bits
  EXPECT_EQ(v.open(bad.data(), bad.size()), ReplayError::bad_length);
  EXPECT_EQ(v.open(good.data(), good.size() - 1), ReplayError::bad_length);
  EXPECT_EQ(v.cycles(), 0u);  // a refused recording leaves nothing to replay
}

}  // namespace
}  // namespace cograsp::app
