// The supervisor's modes and the fault reasons it latches (readable by the host), with the reaction
// each fault has.
#pragma once

#include <cstdint>

namespace cograsp::control {

enum class Mode : std::uint8_t {
  refused = 0,     // the table was refused at boot: drives stay disabled
  enabling = 1,    // drives asked to enable; q_c follows the measured q
  tare = 2,        // F/T bias: the mean wrench over kTareCycles, robots still
  press = 3,       // the admittance presses towards the first table sample (grasp force builds up)
  follow = 4,      // the table's samples, one per cycle
  hold_end = 5,    // the last sample, still pressing
  fault_hold = 6,  // q_c frozen, limited torque, grasp kept as far as possible
  quick_stop = 7,  // drives commanded to quick stop, zero torque
};

enum class Fault : std::uint8_t {
  none = 0,
  table_refused,           // the table check failed (the TableError is recorded too)
  drive_fault,             // a drive reports fault
  drive_timeout,           // a drive's feedback is not fresh for drive_timeout_cycles
  enable_timeout,          // drives not all enabled within enable_timeout_cycles
  ft_error,                // the F/T sensor reports an error
  ft_saturated,            // an F/T axis at its range
  ft_stale,                // the F/T sample counter stands still
  ft_out_of_range,         // an F/T value beyond the sensor's range (also garbage bit patterns)
  following_error,         // |q_c - q| beyond the limit
  grasp_force_low,         // measured normal force below the safety band while carrying
  grasp_force_high,        // above it
  singular,                // J(q_c) close to singular
  cycle_overrun,           // the previous cycle missed its deadline
  press_timeout,           // the grasp force did not settle while pressing
  grasp_correction_limit,  // the grasp-force regulation's correction reached its limit
};

// Drive faults stop the drives; everything else holds the robots with limited torque.
constexpr Mode reaction(Fault f) {
  return (f == Fault::drive_fault || f == Fault::drive_timeout || f == Fault::enable_timeout) ? Mode::quick_stop
         : f == Fault::table_refused                                                          ? Mode::refused
                                                                                              : Mode::fault_hold;
}

// How severe a mode is as a fault's reaction: running modes 0, holding 1, quick stop 2, refused 3.
// A later fault may make the reaction more severe, never less.
constexpr int severity(Mode m) {
  return m == Mode::refused ? 3 : m == Mode::quick_stop ? 2 : m == Mode::fault_hold ? 1 : 0;
}
constexpr Mode more_severe(Mode now, Mode reaction) {
  return severity(reaction) > severity(now) ? reaction : now;
}

struct FaultRecord {
  Fault fault = Fault::none;
  std::uint32_t cycle = 0;       // controller cycle at which it was latched
  std::uint8_t robot = 0;        // 0 or 1 (where it applies)
  std::uint8_t channel = 0;      // joint or F/T axis (where it applies)
  std::uint8_t table_error = 0;  // tables::TableError for table_refused
};

constexpr const char* describe(Fault f) {
  switch (f) {
    case Fault::none:
      return "none";
    case Fault::table_refused:
      return "table refused";
    case Fault::drive_fault:
      return "drive fault";
    case Fault::drive_timeout:
      return "drive feedback timeout";
    case Fault::enable_timeout:
      return "drives did not enable in time";
    case Fault::ft_error:
      return "F/T sensor error";
    case Fault::ft_saturated:
      return "F/T sensor saturated";
    case Fault::ft_stale:
      return "F/T samples stale";
    case Fault::ft_out_of_range:
      return "F/T value out of range";
    case Fault::following_error:
      return "following error beyond limit";
    case Fault::grasp_force_low:
      return "grasp force below safety band";
    case Fault::grasp_force_high:
      return "grasp force above safety band";
    case Fault::singular:
      return "Jacobian close to singular";
    case Fault::cycle_overrun:
      return "cycle overrun";
    case Fault::press_timeout:
      return "grasp force did not settle while pressing";
    case Fault::grasp_correction_limit:
      return "grasp-force correction at its limit";
  }
  return "unknown";
}

constexpr const char* describe(Mode m) {
  switch (m) {
    case Mode::refused:
      return "refused";
    case Mode::enabling:
      return "enabling";
    case Mode::tare:
      return "tare";
    case Mode::press:
      return "press";
    case Mode::follow:
      return "follow";
    case Mode::hold_end:
      return "hold_end";
    case Mode::fault_hold:
      return "fault_hold";
    case Mode::quick_stop:
      return "quick_stop";
  }
  return "unknown";
}

}  // namespace cograsp::control
