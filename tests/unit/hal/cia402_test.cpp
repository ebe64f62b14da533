// The CiA 402 power state machine: statuswords decode to their states, and the master's
// controlwords bring a drive from any state to the one asked for, through the standard's
// transitions only, in a bounded number of cycles.
#include <gtest/gtest.h>

#include "hal/can/cia402.hpp"

namespace cograsp::hal::can::cia402 {
namespace {

constexpr PowerState kStates[] = {PowerState::not_ready_to_switch_on, PowerState::switch_on_disabled,
                                  PowerState::ready_to_switch_on,     PowerState::switched_on,
                                  PowerState::operation_enabled,      PowerState::quick_stop_active,
                                  PowerState::fault_reaction_active,  PowerState::fault};

TEST(Cia402, StatuswordsDecodeToTheirStates) {
  for (PowerState s : kStates) EXPECT_EQ(decode_statusword(statusword_of(s)), s);
  // The standard's masks ignore the other bits (voltage enabled, remote, target reached, ...).
  EXPECT_EQ(decode_statusword(0x1637), PowerState::operation_enabled);
  EXPECT_EQ(decode_statusword(0x0250), PowerState::switch_on_disabled);
  EXPECT_EQ(decode_statusword(0x0008), PowerState::fault);
  EXPECT_EQ(decode_statusword(0x0048), PowerState::unknown);  // switch on disabled and fault at once
  EXPECT_EQ(drive_status(PowerState::unknown), DriveStatus::fault);
}

// Runs the master against the drive's state machine for up to `cycles` cycles.
PowerState drive_to(PowerState start, Goal goal, int cycles, int& used) {
  PowerState s = start;
  std::uint16_t cw = 0;
  for (used = 0; used < cycles; ++used) {
    const bool arrived =
        (goal == Goal::enabled && s == PowerState::operation_enabled) ||
        (goal == Goal::disabled && s == PowerState::switch_on_disabled) ||
        (goal == Goal::quick_stop && (s == PowerState::quick_stop_active || s == PowerState::switch_on_disabled));
    if (arrived) break;
    const std::uint16_t next = next_controlword(s, goal, cw);
    s = drive_transition(s, next, cw);
    cw = next;
  }
  return s;
}

TEST(Cia402, TheMasterEnablesADriveFromAnyStableState) {
  for (PowerState s : {PowerState::switch_on_disabled, PowerState::ready_to_switch_on, PowerState::switched_on,
                       PowerState::operation_enabled, PowerState::quick_stop_active, PowerState::fault}) {
    int used = 0;
    EXPECT_EQ(drive_to(s, Goal::enabled, 10, used), PowerState::operation_enabled) << static_cast<int>(s);
    EXPECT_LE(used, 4) << static_cast<int>(s);  // fault: reset, shutdown, switch on, enable
  }
}

TEST(Cia402, DisablingAndQuickStopReachTheirStates) {
  for (PowerState s : {PowerState::ready_to_switch_on, PowerState::switched_on, PowerState::operation_enabled,
                       PowerState::quick_stop_active}) {
    int used = 0;
    EXPECT_EQ(drive_to(s, Goal::disabled, 5, used), PowerState::switch_on_disabled) << static_cast<int>(s);
    EXPECT_LE(used, 1);
  }
  int used = 0;
  EXPECT_EQ(drive_to(PowerState::operation_enabled, Goal::quick_stop, 5, used), PowerState::quick_stop_active);
  EXPECT_EQ(used, 1);
}

TEST(Cia402, FaultResetNeedsARisingEdge) {
  // A held 0x80 resets once; the master alternates bit 7, so every second cycle is an edge.
  EXPECT_EQ(drive_transition(PowerState::fault, command::fault_reset, command::fault_reset), PowerState::fault);
  EXPECT_EQ(drive_transition(PowerState::fault, command::fault_reset, 0), PowerState::switch_on_disabled);
  EXPECT_EQ(next_controlword(PowerState::fault, Goal::enabled, command::fault_reset), command::disable_voltage);
  EXPECT_EQ(next_controlword(PowerState::fault, Goal::enabled, 0), command::fault_reset);
}

TEST(Cia402, OnlyTheStandardsTransitionsHappen) {
  // Every controlword in every state leads to the same state or to one the standard's graph
  // connects to it (no jump from switch on disabled straight to operation enabled, for example).
  auto allowed = [](PowerState from, PowerState to) {
    using S = PowerState;
    if (from == to) return true;
    switch (from) {
      case S::switch_on_disabled:
        return to == S::ready_to_switch_on;
      case S::ready_to_switch_on:
        return to == S::switched_on || to == S::switch_on_disabled;
      case S::switched_on:
        return to == S::operation_enabled || to == S::ready_to_switch_on || to == S::switch_on_disabled;
      case S::operation_enabled:
        return to == S::switched_on || to == S::ready_to_switch_on || to == S::switch_on_disabled ||
               to == S::quick_stop_active;
      case S::quick_stop_active:
        return to == S::switch_on_disabled || to == S::operation_enabled;
      case S::fault:
        return to == S::switch_on_disabled;
      default:
        return false;
    }
  };
  for (PowerState s : kStates)
    for (unsigned cw = 0; cw < 0x100; ++cw)
      for (unsigned prev : {0u, 0x80u}) {
        const PowerState t = drive_transition(s, static_cast<std::uint16_t>(cw), static_cast<std::uint16_t>(prev));
        EXPECT_TRUE(allowed(s, t)) << static_cast<int>(s) << " --" << cw << "--> " << static_cast<int>(t);
      }
}

}  // namespace
}  // namespace cograsp::hal::can::cia402
