#include "firmware/app/replay.hpp"

#include "firmware/app/text.hpp"

#include <cstring>

namespace cograsp::app {
namespace {

constexpr std::size_t round_up8(std::size_t n) {
  return (n + 7) / 8 * 8;
}
constexpr std::size_t kConfigBlock = round_up8(sizeof(control::FixedControllerConfig));
constexpr std::size_t kInputsRecord = round_up8(sizeof(control::FixedCycleInputs));
constexpr std::size_t kOutputsRecord = round_up8(sizeof(control::FixedCycleOutputs));

std::uint32_t load_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void store_u32(std::uint32_t v, std::uint8_t* p) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}

}  // namespace

std::size_t replay_size(std::uint32_t cycles) {
  return kReplayHeaderSize + kConfigBlock + static_cast<std::size_t>(cycles) * (kInputsRecord + kOutputsRecord);
}

std::size_t replay_config_offset() {
  return kReplayHeaderSize;
}

std::size_t replay_inputs_offset(std::uint32_t cycle) {
  return kReplayHeaderSize + kConfigBlock + static_cast<std::size_t>(cycle) * kInputsRecord;
}

std::size_t replay_outputs_offset(std::uint32_t cycles, std::uint32_t cycle) {
  return replay_inputs_offset(cycles) + static_cast<std::size_t>(cycle) * kOutputsRecord;
}

void write_replay_header(std::uint32_t cycles, std::uint8_t* out) {
  std::memset(out, 0, kReplayHeaderSize);
  const std::uint32_t words[] = {kReplayMagic,
                                 kReplayVersion,
                                 static_cast<std::uint32_t>(sizeof(control::FixedControllerConfig)),
                                 static_cast<std::uint32_t>(sizeof(control::FixedCycleInputs)),
                                 static_cast<std::uint32_t>(sizeof(control::FixedCycleOutputs)),
                                 cycles};
  for (std::size_t k = 0; k < sizeof(words) / sizeof(words[0]); ++k) store_u32(words[k], out + 4 * k);
}

ReplayError ReplayView::open(const std::uint8_t* data, std::size_t size) {
  data_ = nullptr, cycles_ = 0;
  if (size < kReplayHeaderSize) return ReplayError::too_short;
  if (load_u32(data) != kReplayMagic) return ReplayError::bad_magic;
  if (load_u32(data + 4) != kReplayVersion) return ReplayError::bad_version;
  if (load_u32(data + 8) != sizeof(control::FixedControllerConfig) ||
      load_u32(data + 12) != sizeof(control::FixedCycleInputs) ||
      load_u32(data + 16) != sizeof(control::FixedCycleOutputs))
    return ReplayError::layout_mismatch;
  const std::uint32_t cycles = load_u32(data + 20);
  // Compared in 64 bits: a huge cycle count cannot wrap the expected size around.
  const std::uint64_t expected =
      kReplayHeaderSize + kConfigBlock + static_cast<std::uint64_t>(cycles) * (kInputsRecord + kOutputsRecord);
  if (expected != size) return ReplayError::bad_length;
  data_ = data, cycles_ = cycles;
  return ReplayError::ok;
}

void ReplayView::config(control::FixedControllerConfig& out) const {
  std::memcpy(&out, data_ + replay_config_offset(), sizeof(out));
}

void ReplayView::inputs(std::uint32_t cycle, control::FixedCycleInputs& out) const {
  std::memcpy(&out, data_ + replay_inputs_offset(cycle), sizeof(out));
}

void ReplayView::outputs(std::uint32_t cycle, control::FixedCycleOutputs& out) const {
  std::memcpy(&out, data_ + replay_outputs_offset(cycles_, cycle), sizeof(out));
}

std::size_t format_replay_line(const control::FixedController& c, const control::FixedCycleOutputs& out,
                               char (&line)[kReplayLineSize]) {
  char* at = line;
  at = text::put_decimal(at, c.cycle() - 1);  // the cycle just run
  at = text::put(at, " mode ");
  at = text::put_decimal(at, static_cast<std::uint32_t>(c.mode()));
  at = text::put(at, " fault ");
  at = text::put_decimal(at, static_cast<std::uint32_t>(c.fault().fault));
  at = text::put(at, " sample ");
  at = text::put_decimal(at, c.sample());
  for (int r = 0; r < control::kRobots; ++r)
    for (int j = 0; j < control::kJoints; ++j) {
      const auto& d = out.drives[r][j];
      *at++ = ' ';
      *at++ = d.enable ? 'E' : '-';
      *at++ = d.quick_stop ? 'Q' : '-';
      at = text::put_hex(at, static_cast<std::uint32_t>(d.torque.raw));
    }
  *at++ = '\n';
  *at = '\0';
  return static_cast<std::size_t>(at - line);
}

}  // namespace cograsp::app
