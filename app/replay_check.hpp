// A SIL recording (firmware/app/replay.hpp) replayed through the host build of the firmware
// controller: every cycle's line as the Cortex-M image prints it, each cycle's drive commands held
// against the recorded ones, and the cycle timed on the host.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/app/replay.hpp"
#include "firmware/control/fixed_controller.hpp"

namespace cograsp::cli {

// The recording and its table, opened as the controller opens them.
struct Replay {
  std::vector<std::uint8_t> recording, table;
  app::ReplayView view;
  control::FixedControllerConfig config{};
  tables::TableView table_view;
  tables::TableError table_status = tables::TableError::ok;  // a refused table is replayed as refused
  tables::TableFinding table_finding;
};

// Reads both files; throws io::InputError naming the file when the recording is not one.
void open_replay(const std::string& recording_file, const std::string& table_file, Replay& replay);

struct ReplayComparison {
  std::string lines;  // one per cycle
  std::uint32_t differing = 0, first_difference = 0;
};
ReplayComparison replay_and_compare(const Replay& replay);

struct CycleTiming {
  double median_us = 0, max_us = 0;
};
// `cycles` controller cycles (the recording over and over), each timed on its own.
CycleTiming time_cycles(const Replay& replay, long cycles);

}  // namespace cograsp::cli
