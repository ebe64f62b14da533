// The CiA 402 power state machine, both sides: what a statusword (0x6041) says, which controlword
// (0x6040) takes a drive toward the state the controller wants, and how a drive answers a
// controlword (for the simulated drive node). Pure functions: the same on the image and the host.
#pragma once

#include <cstdint>

#include "hal/drive.hpp"

namespace cograsp::hal::can::cia402 {

enum class PowerState : std::uint8_t {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
  unknown,  // a statusword that matches no state (a broken drive or frame)
};

// Statusword bits 0-3, 5, 6 (ready to switch on, switched on, operation enabled, fault, quick
// stop, switch on disabled) against the masks of the standard's state table.
constexpr PowerState decode_statusword(std::uint16_t sw) {
  const unsigned m4f = sw & 0x4Fu, m6f = sw & 0x6Fu;
  if (m4f == 0x00u) return PowerState::not_ready_to_switch_on;
  if (m4f == 0x40u) return PowerState::switch_on_disabled;
  if (m6f == 0x21u) return PowerState::ready_to_switch_on;
  if (m6f == 0x23u) return PowerState::switched_on;
  if (m6f == 0x27u) return PowerState::operation_enabled;
  if (m6f == 0x07u) return PowerState::quick_stop_active;
  if (m4f == 0x0Fu) return PowerState::fault_reaction_active;
  if (m4f == 0x08u) return PowerState::fault;
  return PowerState::unknown;
}

// The statusword a drive reports in a state (bit 4 voltage enabled, bit 9 remote; what the
// simulated drive sends).
constexpr std::uint16_t statusword_of(PowerState s) {
  switch (s) {
    case PowerState::not_ready_to_switch_on:
      return 0x0200;
    case PowerState::switch_on_disabled:
      return 0x0240;
    case PowerState::ready_to_switch_on:
      return 0x0221;
    case PowerState::switched_on:
      return 0x0233;
    case PowerState::operation_enabled:
      return 0x0237;
    case PowerState::quick_stop_active:
      return 0x0217;
    case PowerState::fault_reaction_active:
      return 0x021F;
    case PowerState::fault:
      return 0x0208;
    case PowerState::unknown:
      break;
  }
  return 0x0208;
}

namespace command {
inline constexpr std::uint16_t disable_voltage = 0x0000;
inline constexpr std::uint16_t quick_stop = 0x0002;
inline constexpr std::uint16_t shutdown = 0x0006;
inline constexpr std::uint16_t switch_on = 0x0007;  // also: disable operation
inline constexpr std::uint16_t enable_operation = 0x000F;
inline constexpr std::uint16_t fault_reset = 0x0080;  // acts on the rising edge of bit 7
}  // namespace command

// What the controller asks of a drive: off, following torque commands, or stopped by the drive.
enum class Goal : std::uint8_t { disabled, enabled, quick_stop };

// The controlword that moves a drive in `state` one step toward `goal`. In fault, bit 7 alternates
// with the previous controlword so that every second cycle has the rising edge a reset needs.
constexpr std::uint16_t next_controlword(PowerState state, Goal goal, std::uint16_t previous) {
  if (goal == Goal::disabled) return command::disable_voltage;
  if (goal == Goal::quick_stop)
    return state == PowerState::operation_enabled || state == PowerState::quick_stop_active ? command::quick_stop
                                                                                            : command::disable_voltage;
  switch (state) {
    case PowerState::fault:
      return (previous & command::fault_reset) ? command::disable_voltage : command::fault_reset;
    case PowerState::switch_on_disabled:
      return command::shutdown;
    case PowerState::ready_to_switch_on:
      return command::switch_on;
    case PowerState::switched_on:
    case PowerState::operation_enabled:
    case PowerState::quick_stop_active:
      return command::enable_operation;
    case PowerState::not_ready_to_switch_on:
    case PowerState::fault_reaction_active:
    case PowerState::unknown:
      break;
  }
  return command::disable_voltage;  // wait: the drive moves on its own from these
}

// The state a drive goes to on a controlword (transitions 2-12, 15, 16 of the standard; 0, 1, 13
// and 14 are the drive's own: power-up and faults). `previous` is the last controlword received.
constexpr PowerState drive_transition(PowerState s, std::uint16_t cw, std::uint16_t previous) {
  const bool shutdown = (cw & 0x87u) == 0x06u;
  const bool switch_on = (cw & 0x8Fu) == 0x07u;  // also "disable operation"
  const bool enable = (cw & 0x8Fu) == 0x0Fu;
  const bool disable_voltage = (cw & 0x82u) == 0x00u;
  const bool quick_stop = (cw & 0x86u) == 0x02u;
  const bool reset_edge = (cw & 0x80u) && !(previous & 0x80u);
  switch (s) {
    case PowerState::switch_on_disabled:
      return shutdown ? PowerState::ready_to_switch_on : s;  // 2
    case PowerState::ready_to_switch_on:
      if (switch_on || enable) return PowerState::switched_on;                   // 3
      if (disable_voltage || quick_stop) return PowerState::switch_on_disabled;  // 7
      return s;
    case PowerState::switched_on:
      if (enable) return PowerState::operation_enabled;                          // 4
      if (shutdown) return PowerState::ready_to_switch_on;                       // 6
      if (disable_voltage || quick_stop) return PowerState::switch_on_disabled;  // 10
      return s;
    case PowerState::operation_enabled:
      if (switch_on) return PowerState::switched_on;               // 5
      if (shutdown) return PowerState::ready_to_switch_on;         // 8
      if (disable_voltage) return PowerState::switch_on_disabled;  // 9
      if (quick_stop) return PowerState::quick_stop_active;        // 11
      return s;
    case PowerState::quick_stop_active:
      if (disable_voltage) return PowerState::switch_on_disabled;  // 12
      if (enable) return PowerState::operation_enabled;            // 16
      return s;
    case PowerState::fault:
      return reset_edge ? PowerState::switch_on_disabled : s;  // 15
    case PowerState::not_ready_to_switch_on:
    case PowerState::fault_reaction_active:
    case PowerState::unknown:
      break;
  }
  return s;
}

// The controller's view of a drive's state (hal/drive.hpp).
constexpr DriveStatus drive_status(PowerState s) {
  switch (s) {
    case PowerState::operation_enabled:
      return DriveStatus::enabled;
    case PowerState::quick_stop_active:
      return DriveStatus::quick_stopped;
    case PowerState::fault:
    case PowerState::fault_reaction_active:
    case PowerState::unknown:
      return DriveStatus::fault;
    case PowerState::ready_to_switch_on:
    case PowerState::switched_on:
      return DriveStatus::enabling;
    case PowerState::not_ready_to_switch_on:
    case PowerState::switch_on_disabled:
      break;
  }
  return DriveStatus::disabled;
}

}  // namespace cograsp::hal::can::cia402
