// A recorded controller run, replayed: the controller's configuration and every cycle's inputs as
// the SIL bench saw them, and the outputs its controller gave. The image for Cortex-M and the host
// run the same recording through the same fixed-point controller (firmware/targets/mps2,
// `cograsp replay`); the test suite holds their drive commands against each other, bit for bit.
//
// Layout (little-endian, both ends): a 64-byte header, then the configuration, the inputs of every
// cycle and the outputs of every cycle, each block the raw bytes of the structs on a build where
// they have the sizes the header states (checked: a recording made by a build with another layout
// is refused, not misread).
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/control/fixed_controller.hpp"

namespace cograsp::app {

inline constexpr std::uint32_t kReplayMagic = 0x50524743u;  // "CGRP"
inline constexpr std::uint32_t kReplayVersion = 2;
inline constexpr std::size_t kReplayHeaderSize = 64;

struct ReplayHeader {
  std::uint32_t magic, version;
  std::uint32_t config_size, inputs_size, outputs_size;  // sizeof each struct where recorded
  std::uint32_t cycles;
};

enum class ReplayError : std::uint8_t { ok, too_short, bad_magic, bad_version, layout_mismatch, bad_length };

constexpr const char* describe(ReplayError e) {
  switch (e) {
    case ReplayError::ok:
      return "ok";
    case ReplayError::too_short:
      return "shorter than its header";
    case ReplayError::bad_magic:
      return "not a replay recording (magic)";
    case ReplayError::bad_version:
      return "unsupported version";
    case ReplayError::layout_mismatch:
      return "recorded by a build with other struct sizes";
    case ReplayError::bad_length:
      return "length does not match its cycle count";
  }
  return "unknown";
}

// A checked recording in place; accessors copy out (the bytes need no alignment).
class ReplayView {
 public:
  ReplayError open(const std::uint8_t* data, std::size_t size);
  std::uint32_t cycles() const { return cycles_; }
  void config(control::FixedControllerConfig& out) const;
  void inputs(std::uint32_t cycle, control::FixedCycleInputs& out) const;
  void outputs(std::uint32_t cycle, control::FixedCycleOutputs& out) const;

 private:
  const std::uint8_t* data_ = nullptr;
  std::uint32_t cycles_ = 0;
};

// The size of a recording of n cycles, and writing its parts (the host side).
std::size_t replay_size(std::uint32_t cycles);
void write_replay_header(std::uint32_t cycles, std::uint8_t* out);
std::size_t replay_config_offset();
std::size_t replay_inputs_offset(std::uint32_t cycle);
std::size_t replay_outputs_offset(std::uint32_t cycles, std::uint32_t cycle);

// One line per cycle, the same on every build: cycle, mode, fault, sample, then per drive enable,
// quick stop and the torque command's raw Q15.16 as 8 hex digits. Returns the length (< kLineSize).
inline constexpr std::size_t kReplayLineSize = 256;
std::size_t format_replay_line(const control::FixedController& c, const control::FixedCycleOutputs& out,
                               char (&line)[kReplayLineSize]);

}  // namespace cograsp::app
